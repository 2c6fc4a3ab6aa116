// exercises: GLSL 1.10 fragment shader reading the interpolated gl_Color (the colour written to gl_FrontColor by the vertex shader), gl_FragColor
#version 110

void main()
{
    gl_FragColor = gl_Color;
}
