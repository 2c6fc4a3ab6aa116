// exercises: GLSL 1.10 vertex fog from gl_FogCoord (EXT_fog_coord style) written to gl_FogFragCoord, gl_Color to gl_FrontColor, gl_SecondaryColor to gl_FrontSecondaryColor, gl_ModelViewProjectionMatrix
#version 110

uniform bool useFogCoord;

void main()
{
    vec4 eyePos = gl_ModelViewMatrix * gl_Vertex;
    if (useFogCoord)
        gl_FogFragCoord = gl_FogCoord;
    else
        gl_FogFragCoord = abs(eyePos.z);
    gl_FrontColor = gl_Color;
    gl_FrontSecondaryColor = gl_SecondaryColor;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
