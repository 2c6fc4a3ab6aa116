// exercises: ES 1.00 tangent attribute, light/view vectors moved into tangent space with dot products (no transpose in ES 1.00)
#version 100

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;
uniform vec3 u_lightPosEye;

attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec4 a_tangent;
attribute vec2 a_uv;

varying vec2 v_uv;
varying vec3 v_lightTS;
varying vec3 v_viewTS;

void main()
{
    vec4 eye = u_modelView * vec4(a_position, 1.0);
    vec3 n = normalize(u_normalMatrix * a_normal);
    vec3 t = normalize(u_normalMatrix * a_tangent.xyz);
    vec3 b = cross(n, t) * a_tangent.w;

    vec3 l = u_lightPosEye - eye.xyz;
    v_lightTS = vec3(dot(l, t), dot(l, b), dot(l, n));
    vec3 v = -eye.xyz;
    v_viewTS = vec3(dot(v, t), dot(v, b), dot(v, n));
    v_uv = a_uv;
    gl_Position = u_projection * eye;
}
