// exercises: ES 1.00 `#pragma STDGL invariant(all)` making every output invariant, a textured quad vertex shader with a uv transform from a uniform vec4 (scale and offset), attribute/varying
#version 100
#pragma STDGL invariant(all)

uniform mat4 u_modelViewProjection;
uniform vec4 u_uvTransform;

attribute vec3 a_position;
attribute vec2 a_texcoord;

varying vec2 v_uv;

void main()
{
    v_uv = a_texcoord * u_uvTransform.xy + u_uvTransform.zw;
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
}
