// exercises: ES 1.00 full-screen quad, uv derived from clip-space position, attribute vec2
#version 100

attribute vec2 a_position;

varying vec2 v_uv;

void main()
{
    v_uv = a_position * 0.5 + 0.5;
    gl_Position = vec4(a_position, 0.0, 1.0);
}
