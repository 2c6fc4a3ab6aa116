// exercises: GLSL 1.10 texture coordinate sets 0 to 3: gl_MultiTexCoord0..3 attributes through gl_TextureMatrix[0..3] into gl_TexCoord[0..3], gl_ModelViewProjectionMatrix
#version 110

void main()
{
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_TextureMatrix[1] * (gl_MultiTexCoord1 * vec4(2.0, 2.0, 1.0, 1.0));
    gl_TexCoord[2] = gl_TextureMatrix[2] * gl_MultiTexCoord2;
    gl_TexCoord[3] = gl_TextureMatrix[3] * vec4(gl_MultiTexCoord3.ts, 0.5, 1.0);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
