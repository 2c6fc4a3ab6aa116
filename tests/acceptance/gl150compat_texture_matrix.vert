// exercises: #version 150 compatibility: gl_TextureMatrix[0] and gl_TextureMatrix[1] applied to gl_MultiTexCoord0/1, gl_ModelViewProjectionMatrix * gl_Vertex, gl_Color passed on as gl_FrontColor, user `out` varying next to the compatibility ones
#version 150 compatibility

out float height;

void main()
{
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_TextureMatrix[1] * vec4(gl_MultiTexCoord1.st * 2.0, 0.0, 1.0);
    gl_FrontColor = gl_Color;
    height = gl_Vertex.y * 0.5 + 0.5;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
