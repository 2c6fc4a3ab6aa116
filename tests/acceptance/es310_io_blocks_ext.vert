#version 310 es
// exercises: ESSL 3.10 vertex side of a pair: #extension GL_EXT_shader_io_blocks : require, output interface block without an instance name (members used as plain names), gl_Position
#extension GL_EXT_shader_io_blocks : require
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;

uniform mat4 u_modelViewProjection;

out Varyings {
    vec3 vNormal;
    vec2 vUv;
};

void main() {
    vNormal = a_normal;
    vUv = a_texcoord;
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
}
