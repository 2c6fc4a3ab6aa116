#version 310 es
// exercises: ESSL 3.10 extended integer arithmetic: uaddCarry and usubBorrow with out carry/borrow, umulExtended and imulExtended with out msb/lsb (scalar and uvec2/ivec2 forms), 64-bit-style add across two uint words
// pending: E0300 GLSL error: Unknown function 'uaddCarry' (usubBorrow, umulExtended, imulExtended too)
precision highp float;
precision highp int;

uniform uint u_seed;

in vec2 v_uv;
out vec4 o_color;

void main() {
    uint a = uint(v_uv.x * 65535.0) * 65536u;            // high half-range
    uint b = uint(v_uv.y * 65535.0) * 65536u + 12345u;
    uint carry;
    uint sum = uaddCarry(a, b, carry);
    uint borrow;
    uint diff = usubBorrow(a, b, borrow);
    uvec2 carry2;
    uvec2 sum2 = uaddCarry(uvec2(a, b), uvec2(b, a), carry2);
    uint hi, lo;
    umulExtended(a | 1u, b | 1u, hi, lo);
    uvec2 hi2, lo2;
    umulExtended(uvec2(a, b), uvec2(3u, 5u), hi2, lo2);
    int shi, slo;
    imulExtended(int(a >> 1u) - 1073741824, -7, shi, slo);
    ivec2 shi2, slo2;
    imulExtended(ivec2(int(b >> 8u), -int(a >> 8u)), ivec2(100000, 3), shi2, slo2);
    vec3 c;
    c.r = float(carry) * 0.5 + float(sum >> 24u) / 512.0;
    c.g = float(borrow) * 0.5 + float(diff >> 24u) / 512.0;
    c.b = float(hi >> 24u) / 255.0;
    c += 0.05 * vec3(float(carry2.x + carry2.y), float(hi2.x + hi2.y & 7u) / 7.0, float(shi + 4) / 8.0);
    c += 0.01 * vec3(float(lo & 15u), float(shi2.x & 7), float(sum2.x >> 30u)) + 0.0 * float(u_seed + lo2.x) + 0.0 * float(slo + slo2.y);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
