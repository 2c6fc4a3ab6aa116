// exercises: #version 100 (OpenGL ES 2.0 / WebGL 1), attribute/varying, uniform mat4
#version 100

uniform mat4 u_mvpMatrix;

attribute vec4 a_position;
attribute vec2 a_texCoord;

varying vec2 v_texCoord;

void main()
{
    v_texCoord = a_texCoord;
    gl_Position = u_mvpMatrix * a_position;
}
