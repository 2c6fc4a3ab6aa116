// exercises: #version 150 compatibility vertex stage with user outputs only: gl_ModelViewMatrix, gl_ProjectionMatrix, gl_NormalMatrix, gl_ModelViewMatrixInverse, gl_ModelViewMatrixTranspose, gl_ModelViewProjectionMatrixInverseTranspose, gl_Vertex, gl_Normal, gl_MultiTexCoord0
#version 150 compatibility

out vec3 eyeNormal;
out vec3 eyePos;
out vec3 objectEye;
out vec2 uv;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    eyePos = eye.xyz;
    eyeNormal = gl_NormalMatrix * gl_Normal;
    objectEye = (gl_ModelViewMatrixInverse * vec4(0.0, 0.0, 0.0, 1.0)).xyz * 0.1;
    vec3 viaTranspose = (vec4(gl_Normal, 0.0) * gl_ModelViewMatrixTranspose).xyz;
    eyeNormal = mix(eyeNormal, viaTranspose, 0.5);
    uv = gl_MultiTexCoord0.st + 0.01 * gl_ModelViewProjectionMatrixInverseTranspose[0].xy;
    gl_Position = gl_ProjectionMatrix * eye;
}
