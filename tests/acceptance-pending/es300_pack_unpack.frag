#version 300 es
// exercises: ESSL 3.00 packing built-ins: packSnorm2x16/unpackSnorm2x16, packUnorm2x16/unpackUnorm2x16, packHalf2x16/unpackHalf2x16 round trips, octahedral normal encoding, uint bit inspection of the packed words
// pending: E0301 validation failed: Shader requires capability Capabilities(SHADER_FLOAT16_IN_FLOAT32) (packHalf2x16/unpackHalf2x16)
precision highp float;
precision highp int;

uniform sampler2D u_normals;

in vec2 v_uv;
out vec4 o_color;

vec2 octEncode(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 s = vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * s;
}

vec3 octDecode(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    float t = max(-n.z, 0.0);
    n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
    return normalize(n);
}

void main() {
    vec3 n = normalize(texture(u_normals, v_uv).rgb * 2.0 - 1.0 + vec3(0.0, 0.0, 0.5));
    uint sn = packSnorm2x16(octEncode(n));
    vec3 nd = octDecode(unpackSnorm2x16(sn));
    uint un = packUnorm2x16(v_uv);
    vec2 uvBack = unpackUnorm2x16(un);
    uint hf = packHalf2x16(vec2(v_uv.x * 4.0, -v_uv.y));
    vec2 hfBack = unpackHalf2x16(hf);
    float hiBits = float(un >> 16u) / 65535.0;
    vec3 c = nd * 0.5 + 0.5;
    c = mix(c, vec3(uvBack, hiBits), 0.3);
    c.b = mix(c.b, hfBack.x * 0.25 - hfBack.y * 0.5, 0.3);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
