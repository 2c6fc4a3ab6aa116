// exercises: GLSL 1.10 the transposed and inverted compatibility matrices: gl_ModelViewMatrixTranspose and gl_ProjectionMatrixTranspose as row-vector products, gl_ProjectionMatrixInverse to unproject, gl_ModelViewProjectionMatrixInverse round-trip, gl_NormalMatrix, gl_TexCoord outputs
#version 110

void main()
{
    vec4 eye = gl_Vertex * gl_ModelViewMatrixTranspose;             // == gl_ModelViewMatrix * gl_Vertex
    vec4 clip = eye * gl_ProjectionMatrixTranspose;                 // == gl_ProjectionMatrix * eye
    vec4 backToEye = gl_ProjectionMatrixInverse * clip;
    vec4 backToObject = gl_ModelViewProjectionMatrixInverse * clip;
    vec3 n = gl_NormalMatrix * gl_Normal;
    gl_TexCoord[0] = vec4(backToEye.xyz / backToEye.w * 0.2 + 0.5, 1.0);
    gl_TexCoord[1] = vec4(backToObject.xyz / backToObject.w * 0.5 + 0.5, 1.0);
    gl_TexCoord[2] = vec4(n * 0.5 + 0.5, 1.0);
    gl_Position = clip;
}
