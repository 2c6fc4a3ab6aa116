// exercises: ES 1.00, eye depth varying for fog, lowp colour varying, attribute vec4 colour
#version 100

uniform mat4 u_worldView;
uniform mat4 u_projection;

attribute vec4 a_position;
attribute vec2 a_texcoord;
attribute vec4 a_color;

varying vec2 v_texcoord;
varying float v_fogDepth;
varying lowp vec4 v_color;

void main()
{
    vec4 eye = u_worldView * a_position;
    v_fogDepth = -eye.z;
    v_texcoord = a_texcoord;
    v_color = a_color;
    gl_Position = u_projection * eye;
}
