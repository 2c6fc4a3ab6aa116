// exercises: GLSL 1.30 built-ins at their exactly defined points, from uniform-derived (run-time) and constant arguments: roundEven on halves (0.5, 1.5, 2.5 go to the even neighbour), step at x == edge (1.0), trunc and ceil of negatives, sign of negatives, clamp of ints at both bounds, mod at exact multiples (0)
#version 130

uniform float unit;                             // 0.25 in the oracle's scene, but any value works

in vec2 uv;
out vec4 fragColor;

void main()
{
    float h = 0.5 + 0.0 * unit;                 // a run-time 0.5
    vec4 halves = vec4(h, 3.0 * h, 5.0 * h, -h);            // 0.5, 1.5, 2.5, -0.5
    vec4 re = roundEven(halves);                            // 0, 2, 2, -0
    vec4 reConst = roundEven(vec4(0.5, 1.5, 2.5, -0.5));
    float st = step(h, h);                                  // 1.0
    vec2 tr = trunc(vec2(-2.7, 2.7) + 0.0 * unit);          // -2, 2
    vec2 ce = ceil(vec2(-2.7, -0.2) + 0.0 * unit);          // -2, -0
    float sg = sign(-3.0 + 0.0 * unit);                     // -1
    ivec2 cl = clamp(ivec2(-5, 9) + ivec2(int(unit * 0.0)), 0, 4);   // 0, 4
    float md = mod(6.0 + 0.0 * unit, 2.0 * (h + h + 0.5));  // 6 mod 3 = 0
    float ok = 1.0;
    ok *= all(equal(re, vec4(0.0, 2.0, 2.0, 0.0))) ? 1.0 : 0.5;
    ok *= all(equal(reConst, re)) ? 1.0 : 0.5;
    ok *= (st == 1.0 && tr == vec2(-2.0, 2.0) && ce == vec2(-2.0, 0.0)) ? 1.0 : 0.5;
    ok *= (sg == -1.0 && cl == ivec2(0, 4) && md == 0.0) ? 1.0 : 0.5;
    fragColor = vec4(vec3(uv, 0.5) * ok, 1.0);
}
