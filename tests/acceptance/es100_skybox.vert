// exercises: ES 1.00 skybox vertex, rotation-only view matrix passed as uniform mat3, position.xyww depth trick
#version 100

uniform mat4 u_projection;
uniform mat3 u_viewRotation;

attribute vec3 a_position;

varying vec3 v_dir;

void main()
{
    v_dir = a_position;
    vec4 p = u_projection * vec4(u_viewRotation * a_position, 1.0);
    gl_Position = p.xyww;
}
