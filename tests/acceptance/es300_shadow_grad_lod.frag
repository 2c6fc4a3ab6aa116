#version 300 es
// exercises: ESSL 3.00 sampler2DShadow in the rest of its lookup family: textureGrad, textureGradOffset, textureProjLod, textureProjLodOffset, textureProjGrad, textureLodOffset, plus texture with a depth bias uniform
precision mediump float;
precision highp sampler2DShadow;

uniform sampler2DShadow u_shadow;
uniform float u_bias;

in vec2 v_uv;
in vec4 v_lightCoord;
out vec4 o_color;

void main() {
    vec3 sc = vec3(v_uv, 0.5 + 0.1 * (u_bias - 0.5));
    vec4 pc = vec4(sc * 2.0, 2.0);
    vec2 dx = vec2(0.01, 0.0), dy = vec2(0.0, 0.01);
    float s = 0.0;
    s += texture(u_shadow, sc);
    s += textureGrad(u_shadow, sc, dx, dy);
    s += textureGradOffset(u_shadow, sc, dx, dy, ivec2(1, 0));
    s += textureProjLod(u_shadow, pc, 0.0);
    s += textureProjLodOffset(u_shadow, pc, 0.0, ivec2(0, 1));
    s += textureProjGrad(u_shadow, pc, dx, dy);
    s += textureLodOffset(u_shadow, sc, 0.0, ivec2(-1, -1));
    s /= 7.0;
    vec3 c = mix(vec3(0.15, 0.2, 0.3), vec3(0.95, 0.9, 0.8), s) * (0.8 + 0.2 * v_uv.x);
    o_color = vec4(c, 1.0);
}
