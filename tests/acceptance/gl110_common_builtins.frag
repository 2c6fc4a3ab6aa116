// exercises: GLSL 1.10 common built-ins on float and vector arguments: abs, sign, floor, ceil, fract, mod(vec, float) and mod(vec, vec), min/max with vector and scalar second arguments, clamp with vector and scalar bounds
#version 110

uniform vec2 scale;
uniform float lo;

varying vec2 uv;
varying vec3 base;

void main()
{
    vec2 p = uv * 2.0 - vec2(1.0, 0.9);
    vec2 a = abs(p);
    vec2 s = sign(p) * 0.5 + 0.5;

    // a coarse tiling: few hard edges, each costs a pixel row
    vec2 cell = floor(uv * 3.0) / 3.0;
    vec2 top = ceil(uv * 2.0) / 2.0;
    vec2 f = fract(uv * 1.5 + 0.25);
    vec3 m1 = mod(base * 5.0, 1.75) / 1.75;
    vec2 m2 = mod(uv * 4.0 + 0.3, vec2(1.5, 2.5)) / vec2(1.5, 2.5);

    vec3 lower = min(base, vec3(0.7, 0.6, 0.8));
    vec3 upper = max(base, 0.35);
    vec3 c1 = clamp(base * 1.5 - 0.2, vec3(0.1, 0.0, lo), vec3(0.9, 1.0, 0.95));
    float c2 = clamp(a.x + a.y, 0.2, 0.8);
    float span = max(scale.x, scale.y) - min(scale.x, 0.3);

    vec3 color = 0.25 * (lower + upper) + 0.2 * c1;
    color += 0.1 * vec3(cell, top.x * top.y) + 0.08 * vec3(f, s.x * s.y);
    color += 0.1 * vec3(m1.x, m2) + vec3(0.05 * c2, 0.05 * m1.y, 0.05 * m1.z * span);
    gl_FragColor = vec4(min(color, 1.0), 1.0);
}
