#version 310 es
// exercises: ESSL 3.10 packing built-ins: packUnorm4x8/unpackUnorm4x8 and packSnorm4x8/unpackSnorm4x8 round trips (colour quantised to 8 bits per channel), byte extraction from the packed uint with shifts and masks, RGBM-style encoding
precision highp float;
precision highp int;

uniform sampler2D u_tex;
uniform float u_range;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec4 c = texture(u_tex, v_uv);
    vec3 hdr = c.rgb * (1.0 + u_range * 3.0);
    float m = clamp(max(max(hdr.r, hdr.g), max(hdr.b, 1e-3)) / 4.0, 0.0, 1.0);
    m = ceil(m * 255.0) / 255.0;
    uint rgbm = packUnorm4x8(vec4(hdr / (m * 4.0), m));
    vec4 dec = unpackUnorm4x8(rgbm);
    vec3 restored = dec.rgb * dec.a * 4.0;
    uint sn = packSnorm4x8(vec4(v_uv * 2.0 - 1.0, -0.5, 0.25));
    vec4 snBack = unpackSnorm4x8(sn);
    float byte3 = float((rgbm >> 24u) & 0xffu) / 255.0;
    vec3 outc = restored / (1.0 + restored);
    outc = mix(outc, vec3(snBack.xy * 0.5 + 0.5, byte3), 0.3);
    outc.b += 0.05 * (snBack.z + snBack.w);
    o_color = vec4(clamp(outc, 0.0, 1.0), 1.0);
}
