#version 300 es
// exercises: ESSL 3.00 16-bit normalised packing: packSnorm2x16/unpackSnorm2x16 for an octahedral normal encoding round trip, packUnorm2x16/unpackUnorm2x16 for a uv round trip, bit inspection of the packed uint words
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
    vec3 n = normalize(texture(u_normals, v_uv).rgb * 2.0 - 1.0 + vec3(0.0, 0.0, 1.5));
    uint sn = packSnorm2x16(octEncode(n));
    vec3 nd = octDecode(unpackSnorm2x16(sn));
    uint un = packUnorm2x16(v_uv);
    vec2 uvBack = unpackUnorm2x16(un);
    float hiBits = float(un >> 16u) / 65535.0;
    float loBits = float(sn & 0xffffu) / 65535.0;
    vec3 c = nd * 0.5 + 0.5;
    c = mix(c, vec3(uvBack, hiBits), 0.3);
    c.b = mix(c.b, loBits, 0.1);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
