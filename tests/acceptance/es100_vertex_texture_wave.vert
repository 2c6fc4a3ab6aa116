// exercises: ES 1.00 vertex texture fetch with texture2DLod (vertex stage only), water displacement with sin, uniform float time
#version 100

uniform mat4 u_mvp;
uniform sampler2D u_displacement;
uniform float u_time;
uniform float u_amplitude;

attribute vec3 a_position;
attribute vec2 a_uv;

varying vec2 v_uv;
varying float v_height;

void main()
{
    vec2 scroll = a_uv + vec2(u_time * 0.05, u_time * 0.03);
    float h = texture2DLod(u_displacement, scroll, 0.0).r;
    h += 0.25 * sin(a_position.x * 4.0 + u_time);
    v_height = h;
    v_uv = a_uv;
    gl_Position = u_mvp * vec4(a_position.x, a_position.y + h * u_amplitude, a_position.z, 1.0);
}
