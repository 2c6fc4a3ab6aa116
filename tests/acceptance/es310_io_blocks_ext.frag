#version 310 es
// exercises: ESSL 3.10 fragment side of a pair: #extension GL_EXT_shader_io_blocks : require, input interface block without an instance name matched by block name, texture and wrap-around lighting
#extension GL_EXT_shader_io_blocks : require
precision mediump float;

uniform sampler2D u_tex;

in Varyings {
    vec3 vNormal;
    vec2 vUv;
};

out vec4 o_color;

void main() {
    vec3 n = normalize(vNormal + vec3(vUv - 0.5, 0.25));
    float wrap = clamp((dot(n, normalize(vec3(0.4, 0.5, 0.8))) + 0.5) / 1.5, 0.0, 1.0);
    o_color = vec4(texture(u_tex, vUv).rgb * (0.2 + 0.8 * wrap), 1.0);
}
