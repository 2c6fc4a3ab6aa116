// exercises: GLSL 1.20 cube-map reflection in world space with the matrix Inverse/Transpose built-ins: gl_ModelViewMatrixInverse (eye position in object space), gl_ModelViewMatrixTranspose (light direction back to object space), gl_ModelViewMatrixInverseTranspose, gl_TextureMatrix[0] holding the model matrix, gl_TextureMatrixInverseTranspose[0] for normals
#version 120

varying vec3 reflectDir;
varying vec3 worldNormal;
varying float diffuse;
varying float rim;

void main()
{
    // camera position in object space: the translation column of the inverse model-view
    vec3 eyeObj = gl_ModelViewMatrixInverse[3].xyz;
    vec3 incident = normalize(gl_Vertex.xyz - eyeObj);
    vec3 r = reflect(incident, normalize(gl_Normal));

    // the application loads the model matrix into texture unit 0 (classic OpenGL trick)
    reflectDir = mat3(gl_TextureMatrix[0]) * r;
    worldNormal = normalize(mat3(gl_TextureMatrixInverseTranspose[0]) * gl_Normal);

    // eye-space light direction rotated back into object space: the transpose is the inverse rotation
    vec3 lightObj = normalize(mat3(gl_ModelViewMatrixTranspose) * gl_LightSource[0].position.xyz);
    vec3 eyeNormal = normalize(mat3(gl_ModelViewMatrixInverseTranspose) * gl_Normal);
    diffuse = max(dot(normalize(gl_Normal), lightObj), 0.0);
    rim = 1.0 - abs(eyeNormal.z);

    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
