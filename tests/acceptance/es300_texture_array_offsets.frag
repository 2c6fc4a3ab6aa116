#version 300 es
// exercises: ESSL 3.00 sampler2DArray offset lookups: textureLodOffset and textureGradOffset with constant ivec2 offsets on two layers, compared side by side with the plain textureLod/textureGrad lookups
precision highp float;
precision highp sampler2DArray;

uniform sampler2DArray u_layers;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 p0 = vec3(v_uv, 0.0);
    vec3 p1 = vec3(v_uv, 1.0);
    vec4 a = textureLodOffset(u_layers, p0, 0.0, ivec2(3, -2));
    vec4 b = textureGradOffset(u_layers, p1, vec2(0.01, 0.0), vec2(0.0, 0.01), ivec2(-1, 4));
    vec4 c = textureLod(u_layers, p1, 1.0);
    o_color = vec4(mix(mix(a.rgb, b.rgb, 0.5), c.rgb, 0.25), 1.0);
}
