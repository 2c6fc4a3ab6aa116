// exercises: ES 1.00 vertex shader of a rim-lit toon pair: attribute/varying, uniform mat4 model/view/projection chain, mat3 normal matrix built from mat4 columns, view-space position and normal out
#version 100

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;

attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec2 a_uv;

varying vec3 v_normal;
varying vec3 v_viewPos;
varying vec2 v_uv;

void main()
{
    mat4 mv = u_view * u_model;
    mat3 nm = mat3(mv[0].xyz, mv[1].xyz, mv[2].xyz);
    vec4 vp = mv * vec4(a_position, 1.0);
    v_viewPos = vp.xyz;
    v_normal = nm * a_normal;
    v_uv = a_uv;
    gl_Position = u_projection * vp;
}
