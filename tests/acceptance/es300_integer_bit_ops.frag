#version 300 es
// exercises: ESSL 3.00 int and uint arithmetic and bit operators: % on non-negative ints, << >> & | ^ ~ on int, uint, ivec and uvec, compound <<= >>= &= |= ^= %=, u and U literal suffixes, uint(int) and int(uint) conversions, uvec2(ivec2), gl_FragCoord to ivec2 for an XOR pattern
precision highp float;
precision highp int;

uniform uint u_mask;
uniform int u_shift;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 px = ivec2(v_uv * 64.0);
    int x = px.x, y = px.y;
    int pattern = (x ^ y) & 63;
    int checker = ((x >> 3) + (y >> 3)) % 2;
    uint ux = uint(x), uy = uint(y);
    uint bits = (ux << 2u) | (uy >> 1u);
    bits &= 0xFFu;
    bits ^= 0x55U;
    uint inv = ~bits & 255u;
    uvec2 uv2 = uvec2(px) * 3u + uvec2(1u, 2u);
    uv2 %= uvec2(7u, 5u);
    ivec2 sh = ivec2(1) << ivec2(u_shift, u_shift + 1);
    int acc = 5;
    acc <<= 2;   // 20
    acc >>= 1;   // 10
    acc |= 1;    // 11
    acc &= 14;   // 10
    acc ^= 3;    // 9
    acc %= 4;    // 1
    uint masked = (uint(pattern) & (u_mask | 7u)) + uint(sh.x + sh.y);
    vec3 c = vec3(float(pattern) / 63.0, float(inv) / 255.0, float(checker));
    c = mix(c, vec3(vec2(uv2) / vec2(6.0, 4.0), float(masked % 16u) / 15.0), 0.4);
    c *= 0.8 + 0.2 * float(acc);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
