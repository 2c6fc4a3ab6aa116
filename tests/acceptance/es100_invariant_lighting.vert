// exercises: ES 1.00 vertex side of a pair: `invariant gl_Position;` redeclaration, `invariant varying` output, Gouraud lighting with a point and a directional light per vertex, uniform mat3 normal matrix, attribute vec4 colour
#version 100
invariant gl_Position;

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;
uniform vec3 u_lightPosition;
uniform vec3 u_lightColor;

attribute vec4 a_position;
attribute vec3 a_normal;
attribute vec4 a_color;

invariant varying vec4 v_color;
varying vec2 v_depth;

void main()
{
    vec4 eye = u_modelView * vec4(a_position.xyz, 1.0);
    vec3 n = normalize(u_normalMatrix * a_normal);
    vec3 l1 = normalize(u_lightPosition - eye.xyz + vec3(0.0, 0.0, 0.01));
    vec3 l2 = normalize(vec3(-0.4, 0.6, 0.7));
    float d = max(dot(n, l1), 0.0) + 0.5 * max(dot(n, l2), 0.0);
    vec3 h = normalize(l1 + vec3(0.0, 0.0, 1.0));
    float s = pow(max(dot(n, h), 0.0), 16.0);
    vec3 base = a_color.rgb * 0.5 + 0.25;
    v_color = vec4(base * (0.2 + d * u_lightColor) + vec3(s * 0.3), 1.0);
    v_depth = eye.zw;
    gl_Position = u_projection * eye;
}
