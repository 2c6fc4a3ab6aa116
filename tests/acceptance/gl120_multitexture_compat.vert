// exercises: GLSL 1.20 multitexturing with gl_MultiTexCoord0..3 through gl_TextureMatrix[0..3] into gl_TexCoord[0..3], gl_Color to gl_FrontColor, ftransform()
#version 120

void main()
{
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_TextureMatrix[1] * gl_MultiTexCoord1;
    gl_TexCoord[2] = gl_TextureMatrix[2] * gl_MultiTexCoord2;
    gl_TexCoord[3] = gl_TextureMatrix[3] * gl_MultiTexCoord3;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
