#version 300 es
// exercises: ESSL 3.00 rounding and clamping built-ins: trunc, round, roundEven, floor, ceil and fract on negative and positive values, mix(vec, vec, bvec), min/max/clamp with int, uint, ivec and uvec overloads, abs/sign of int and ivec
precision highp float;
precision highp int;

uniform float u_levels;
uniform int u_offset;

in vec2 v_uv;
out vec4 fragColor;

void main() {
    vec2 p = (v_uv - 0.5) * 9.0 + 0.123;  // avoids exact .5 ties
    vec2 t = trunc(p);
    vec2 r = round(p);
    vec2 re = roundEven(p * 1.3);
    vec2 fl = floor(p), ce = ceil(p);
    vec2 q = (t - fl) + (ce - r);         // each in [-1, 1]
    bvec2 neg = lessThan(p, vec2(0.0));
    vec2 picked = mix(fract(p), 1.0 - fract(p), neg);
    ivec2 ip = ivec2(t);
    ivec2 ai = abs(ip);
    ivec2 si = sign(ip);
    int lo = min(ai.x, ai.y);
    int hi = max(ai.x + u_offset, 2);
    ivec2 cl = clamp(ip, ivec2(-2), ivec2(3));
    uvec2 up = uvec2(ai);
    uint um = min(up.x, 3u) + max(up.y, 1u);
    uvec2 uc = clamp(up, uvec2(1u), uvec2(4u));
    vec3 c = vec3(picked, 0.5);
    c += 0.08 * vec3(q, float(lo) - float(hi) * 0.25);
    c += 0.05 * vec3(vec2(si), float(um)) + 0.03 * vec3(vec2(cl), float(uc.x + uc.y));
    c.b += 0.05 * (re.x - round(p.x * 1.3)) + 0.02 * u_levels;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
