// exercises: GLSL 1.10 fixed-function texturing path: gl_TextureMatrix[0] * gl_MultiTexCoord0 into gl_TexCoord[0], the transposed texture matrix (gl_TextureMatrixTranspose[0]) applied as a row-vector product into gl_TexCoord[1], gl_Color into gl_FrontColor, ftransform()
#version 110

void main()
{
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_MultiTexCoord0 * gl_TextureMatrixTranspose[0];   // the same, written as v * M^T
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
