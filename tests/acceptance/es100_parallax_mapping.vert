// exercises: ES 1.00 vertex shader for parallax mapping: tangent-space basis from normal and tangent attributes (cross for the bitangent), view and light vectors transformed into tangent space with a mat3 built from columns and transposed by hand (dot products)
#version 100

uniform mat4 u_mvp;
uniform vec3 u_cameraPosition;
uniform vec3 u_lightPosition;

attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec3 a_tangent;
attribute vec2 a_texcoord;

varying vec2 v_uv;
varying vec3 v_viewTS;
varying vec3 v_lightTS;

void main()
{
    vec3 n = normalize(a_normal);
    vec3 t = normalize(a_tangent - n * dot(n, a_tangent));
    vec3 b = cross(n, t);
    vec3 toEye = u_cameraPosition - a_position;
    vec3 toLight = u_lightPosition - a_position;
    v_viewTS = vec3(dot(toEye, t), dot(toEye, b), dot(toEye, n));
    v_lightTS = vec3(dot(toLight, t), dot(toLight, b), dot(toLight, n));
    v_uv = a_texcoord;
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
