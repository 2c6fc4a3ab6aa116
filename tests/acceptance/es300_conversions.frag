#version 300 es
// exercises: ESSL 3.00 constructor conversions: int(float) truncating toward zero for negative values, uint(float) and uint(int) of non-negative values, bool(float) and bool(int), float(bool), ivec2(bvec2), vec3(bvec3), bvec2(ivec2), uvec2(vec2), vec4(ivec4), int(uint) and uint(int) bit-preserving for large values, scalar-to-vector and vector-dropping constructors
precision highp float;
precision highp int;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 p = (v_uv - 0.5) * 7.0 + 0.05;          // -3.45..3.55
    ivec2 t = ivec2(p);                           // toward zero
    ivec2 f = ivec2(floor(p));
    ivec2 diff = t - f;                           // 1 where p < 0 and not integral, else 0
    uvec2 u = uvec2(abs(p));
    uint big = uint(-2);                          // 4294967294
    int back = int(big);                          // -2
    bool bf = bool(p.x);                          // p.x != 0
    bool bi = bool(t.y);
    bvec2 bv = bvec2(t);
    ivec2 ib = ivec2(bv);
    vec3 vb = vec3(bvec3(bf, bi, diff.x == 1));
    vec4 fi = vec4(ivec4(t, diff));
    vec2 dropped = vec2(vec4(v_uv, 0.0, 1.0));
    vec3 splat = vec3(0.1);
    vec3 c = texture(u_tex, v_uv).rgb * 0.4;
    c += 0.1 * vec3(diff, float(back + 3));
    c += 0.05 * vec3(vec2(u), float(big >> 31u)) + 0.05 * vb + 0.02 * vec3(ib, 0.0);
    c += 0.01 * fi.xyz + 0.1 * vec3(dropped, 0.0) * 0.5 + splat * float(bf);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
