// exercises: ES 1.00 vertex attributes declared wider than their streams: vec4 position from a 3-component stream (w defaults to 1) used directly in gl_Position = mvp * a_position, vec4 normal (w = 1), vec4 texture coordinate from a 2-component stream (z = 0, w = 1), partial writes of gl_Position (xy then zw)
#version 100

uniform mat4 u_modelViewProjection;

attribute vec4 a_position;
attribute vec4 a_normal;
attribute vec4 a_texcoord;

varying vec4 v_extra;
varying vec2 v_uv;

void main()
{
    vec4 p = u_modelViewProjection * a_position;
    gl_Position.xy = p.xy;
    gl_Position.zw = p.zw;
    v_extra = vec4(a_normal.w, a_texcoord.z, a_texcoord.w, a_position.w) * 0.5 + vec4(a_normal.xyz * 0.25, 0.0);
    v_uv = a_texcoord.xy;
}
