#version 300 es
// exercises: ESSL 3.00 sampler2D lookup family in uniform control flow: texture with bias, textureProj (vec3 and vec4, with bias), textureLod, textureOffset, textureProjOffset, textureLodOffset, textureProjLod, textureProjLodOffset, textureGrad, textureGradOffset, textureProjGrad, textureProjGradOffset
precision mediump float;

uniform sampler2D u_tex;
uniform float u_lod;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 dx = vec2(0.004, 0.0), dy = vec2(0.0, 0.004);
    vec3 p3 = vec3(v_uv * 1.5, 1.5);
    vec4 p4 = vec4(v_uv * 0.5, 0.3, 0.5);
    vec4 s = vec4(0.0);
    s += texture(u_tex, v_uv, 0.5);
    s += textureProj(u_tex, p3);
    s += textureProj(u_tex, p4, 0.25);
    s += textureLod(u_tex, v_uv, u_lod * 2.0);
    s += textureOffset(u_tex, v_uv, ivec2(2, -1));
    s += textureProjOffset(u_tex, p3, ivec2(-3, 1));
    s += textureLodOffset(u_tex, v_uv, 1.0, ivec2(1, 1));
    s += textureProjLod(u_tex, p4, 0.0);
    s += textureProjLodOffset(u_tex, p3, 1.0, ivec2(0, 2));
    s += textureGrad(u_tex, v_uv, dx * 3.0, dy * 3.0);
    s += textureGradOffset(u_tex, v_uv, dx, dy, ivec2(-2, 0));
    s += textureProjGrad(u_tex, p4, dx, dy);
    s += textureProjGradOffset(u_tex, p3, dx, dy, ivec2(1, -2));
    o_color = vec4(s.rgb / 13.0, 1.0);
}
