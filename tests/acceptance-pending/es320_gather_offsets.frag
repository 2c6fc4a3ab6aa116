#version 320 es
// exercises: ESSL 3.20 textureGatherOffsets with a const ivec2[4] offset array, textureGatherOffset with a non-constant offset (dynamic in 3.20), averaged 16-texel box filter on the green channel
// pending: E0300 GLSL error: Unknown function 'textureGatherOffsets'
precision highp float;

uniform sampler2D u_tex;
uniform int u_step;

in vec2 v_uv;
out vec4 o_color;

const ivec2 kOffsets[4] = ivec2[4](ivec2(-2, -2), ivec2(2, -2), ivec2(-2, 2), ivec2(2, 2));

void main() {
    vec4 g = textureGatherOffsets(u_tex, v_uv, kOffsets, 1);
    vec4 r = textureGatherOffset(u_tex, v_uv, ivec2(u_step, -u_step));
    vec3 base = texture(u_tex, v_uv).rgb;
    o_color = vec4(base * 0.5 + 0.5 * vec3(dot(r, vec4(0.25)), dot(g, vec4(0.25)), base.b), 1.0);
}
