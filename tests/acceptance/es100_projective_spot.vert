// exercises: ES 1.00 vertex side of a projective-texturing pair: projector view-projection matrix with a constant bias matrix (mat4 of 16 scalars, column-major), varying vec4 projective coordinate, eye-space light vector
#version 100

uniform mat4 u_modelViewProjection;
uniform mat4 u_model;
uniform mat4 u_projectorViewProjection;
uniform vec3 u_lightPosition;

attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec2 a_texcoord;

varying vec4 v_projCoord;
varying vec3 v_normal;
varying vec3 v_toLight;
varying vec2 v_uv;

const mat4 bias = mat4(0.5, 0.0, 0.0, 0.0,
                       0.0, 0.5, 0.0, 0.0,
                       0.0, 0.0, 0.5, 0.0,
                       0.5, 0.5, 0.5, 1.0);

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_projCoord = bias * u_projectorViewProjection * world;
    v_normal = mat3(u_model) * a_normal;
    v_toLight = u_lightPosition - world.xyz;
    v_uv = a_texcoord;
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
}
