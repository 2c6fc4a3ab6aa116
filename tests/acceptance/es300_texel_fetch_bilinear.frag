#version 300 es
// exercises: ESSL 3.00 texelFetch on sampler2D at levels 0 and 1 with explicit neighbour coordinates (base + ivec2(1, 0) ...), textureSize with a lod argument, manual bilinear filtering of a pixel-art sprite, clamp on ivec2
precision highp float;
precision highp int;

uniform sampler2D u_sprite;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 size0 = textureSize(u_sprite, 0);
    ivec2 size1 = textureSize(u_sprite, 1);
    vec2 pos = v_uv * vec2(size0) - 0.5;
    ivec2 base = clamp(ivec2(floor(pos)), ivec2(0), size0 - 2);
    vec2 f = clamp(pos - vec2(base), 0.0, 1.0);
    vec4 a = texelFetch(u_sprite, base, 0);
    vec4 b = texelFetch(u_sprite, base + ivec2(1, 0), 0);
    vec4 c = texelFetch(u_sprite, base + ivec2(0, 1), 0);
    vec4 d = texelFetch(u_sprite, base + ivec2(1), 0);
    vec4 bilinear = mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
    ivec2 coarse = clamp(ivec2(v_uv * vec2(size1)), ivec2(0), size1 - 1);
    vec4 mip = texelFetch(u_sprite, coarse, 1);
    vec4 outc = mix(bilinear, mip, 0.25);
    outc.b = mix(outc.b, float(size0.x + size1.y) / 128.0, 0.2);
    o_color = vec4(outc.rgb, 1.0);
}
