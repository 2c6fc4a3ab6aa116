#version 300 es
// exercises: ESSL 3.00 run-time built-ins on edge values fed through a uniform so they are not folded: mod of negatives (floor-based), fract of negatives, sign(0), step exactly at the edge, int() of negative floats, >> of negative ints (arithmetic), & of negative ints, uint wrap-around on +, atan(y, x) with x < 0, roundEven on ties, min/max/clamp on negative ints
precision highp float;
precision highp int;

uniform float u_one;       // the oracle gives floats in 0.25..0.875: u_one / u_one == 1
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

float ok(float v, float expected) { return 1.0 - smoothstep(0.0, 1e-3, abs(v - expected)); }

void main() {
    float one = u_one / u_one;
    int ione = int(one + 0.5);
    float score = 0.0;
    score += ok(mod(-1.0 * one, 3.0), 2.0);
    score += ok(fract(-0.25 * one), 0.75);
    score += ok(floor(-0.5 * one) + ceil(-1.5 * one), -2.0);
    score += ok(trunc(-2.7 * one), -2.0);
    score += ok(roundEven(2.5 * one) + roundEven(-3.5 * one), -2.0);
    score += ok(dot(sign(vec3(-2.0, 0.0, 3.0) * one), vec3(1.0, 10.0, 100.0)), 99.0);
    score += ok(step(0.5, 0.5 * one) + clamp(1.7 * one, 0.0, 1.0), 2.0);
    score += ok(float(int(-1.7 * one)), -1.0);
    score += ok(float((-8 * ione) >> 1), -4.0);
    score += ok(float((-1 * ione) & 255), 255.0);
    score += ok(float(uint(4294967295.0 * 0.0) + (4294967295u * uint(ione)) + 2u), 1.0);
    score += ok(atan(1.0 * one, -1.0 * one), 2.3561945);
    score += ok(pow(4.0 * one, 0.5) + exp2(3.0 * one) + log2(8.0 * one) + inversesqrt(16.0 * one), 13.25);
    ivec2 mm = max(ivec2(-3, 5) * ione, ivec2(2, -7)) + min(ivec2(-3, 5) * ione, ivec2(2, -7));
    score += ok(float(mm.x * 10 + mm.y), -12.0);
    score += ok(smoothstep(0.0, 2.0, 1.0 * one) + mix(2.0, 6.0, 0.25 * one), 3.5);
    vec3 tex = texture(u_tex, v_uv).rgb;
    o_color = vec4(tex * (score / 15.0), 1.0);
    o_color.g = mix(o_color.g, score / 15.0, 0.5);
}
