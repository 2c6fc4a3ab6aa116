// exercises: ES 1.00 vertex shader for a reflective object: world-space reflection vector computed per vertex with reflect, uniform camera position, eye vector, mat4 model matrix, mat3(model) normal transform
#version 100

uniform mat4 u_model;
uniform mat4 u_viewProjection;
uniform vec3 u_cameraPosition;

attribute vec3 a_position;
attribute vec3 a_normal;

varying vec3 v_reflect;
varying vec3 v_refract;
varying float v_fresnel;

void main()
{
    vec4 world = u_model * vec4(a_position, 1.0);
    vec3 n = normalize(mat3(u_model) * a_normal);
    vec3 i = normalize(world.xyz - u_cameraPosition);
    v_reflect = reflect(i, n);
    v_refract = refract(i, n, 0.66);
    v_fresnel = clamp(0.1 + 0.9 * pow(max(1.0 + dot(i, n), 0.0), 3.0), 0.0, 1.0);
    gl_Position = u_viewProjection * world;
}
