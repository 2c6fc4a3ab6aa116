// exercises: GLSL 1.20 the upper texture coordinate sets: gl_MultiTexCoord4..7 (fed from the mesh's first set) into gl_TexCoord[4..7], gl_TextureMatrix[4..7], gl_MaxTextureCoords, ftransform
#version 120

void main()
{
    gl_TexCoord[4] = gl_TextureMatrix[4] * gl_MultiTexCoord4;
    gl_TexCoord[5] = gl_TextureMatrix[5] * gl_MultiTexCoord5 * 1.5;
    gl_TexCoord[6] = gl_TextureMatrix[6] * vec4(gl_MultiTexCoord6.st, float(gl_MaxTextureCoords) / 16.0, 1.0);
    gl_TexCoord[7] = gl_TextureMatrix[7] * gl_MultiTexCoord7.tspq;
    gl_Position = ftransform();
}
