// exercises: no #version line, scrolling and rotating texture coordinates in the vertex stage from a time uniform (kept small with mod), a mat2 rotation built from cos/sin, attribute/varying
uniform mat4 u_mvp;
uniform float u_time;
uniform vec2 u_scroll;

attribute vec4 a_position;
attribute vec2 a_texCoord;

varying vec2 v_texCoord;
varying vec2 v_rotated;

void main()
{
    float t = mod(u_time, 10.0);
    v_texCoord = a_texCoord + u_scroll * t * 0.1;
    float a = 0.3 * t;
    mat2 r = mat2(cos(a), sin(a), -sin(a), cos(a));
    v_rotated = r * (a_texCoord - 0.5) + 0.5;
    gl_Position = u_mvp * a_position;
}
