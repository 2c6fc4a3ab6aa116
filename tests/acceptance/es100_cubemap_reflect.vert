// exercises: ES 1.00 world-space reflection vector per vertex for a cube map, attribute/varying, uniform mat4 model/view/projection, uniform mat3 normal matrix, camera position uniform
#version 100

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;
uniform vec3 u_cameraPos;

attribute vec3 a_position;
attribute vec3 a_normal;

varying vec3 v_reflect;
varying vec3 v_normal;

void main()
{
    vec4 world = u_model * vec4(a_position, 1.0);
    vec3 n = normalize(u_normalMatrix * a_normal);
    v_reflect = reflect(normalize(world.xyz - u_cameraPos), n);
    v_normal = n;
    gl_Position = u_projection * u_view * world;
}
