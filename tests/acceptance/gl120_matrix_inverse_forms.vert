// exercises: GLSL 1.20 the remaining inverse/transpose compatibility matrices: gl_ModelViewProjectionMatrixTranspose, gl_ModelViewProjectionMatrixInverseTranspose, gl_ProjectionMatrixInverseTranspose, gl_TextureMatrixInverse[0], gl_TextureMatrixInverseTranspose[0], gl_ModelViewMatrixInverseTranspose, checked through round trips written to gl_TexCoord
#version 120

void main()
{
    vec4 clip = gl_Vertex * gl_ModelViewProjectionMatrixTranspose;            // == MVP * v
    // (M^-1)^T applied as a row vector is M^-1 applied as a column vector
    vec4 object = clip * gl_ModelViewProjectionMatrixInverseTranspose;
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec4 clip2 = gl_ProjectionMatrix * eye;
    vec4 eyeBack = clip2 * gl_ProjectionMatrixInverseTranspose;
    vec4 tc = gl_TextureMatrixInverse[0] * (gl_TextureMatrix[0] * gl_MultiTexCoord0);
    vec4 tc2 = gl_MultiTexCoord0 * gl_TextureMatrixInverseTranspose[0];
    vec3 n = mat3(gl_ModelViewMatrixInverseTranspose) * gl_Normal;
    gl_TexCoord[0] = vec4(object.xyz / object.w * 0.5 + 0.5, 1.0);
    gl_TexCoord[1] = vec4(eyeBack.xyz / eyeBack.w * 0.3 + 0.5, 1.0);
    gl_TexCoord[2] = vec4(tc.st, tc2.st);
    gl_TexCoord[3] = vec4(normalize(n) * 0.5 + 0.5, 1.0);
    gl_Position = clip;
}
