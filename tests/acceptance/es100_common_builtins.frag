// exercises: ES 1.00 common built-ins, float and genType-with-float overloads: abs, sign, floor, ceil, fract, mod(x, y) and mod(vec, float), min/max(vec, float), clamp(vec, float, float), mix(vec, vec, vec), step(float, vec), smoothstep(float, float, vec) and smoothstep(vec, vec, vec)
#version 100
precision mediump float;

uniform vec2 u_tiles;
uniform vec3 u_tintA;
uniform vec3 u_tintB;

varying vec2 v_uv;

void main()
{
    vec2 p = v_uv * 6.0 - 3.0;
    vec2 cell = floor(p * u_tiles + 0.001);
    vec2 up = ceil(p);
    vec2 f = fract(p * 1.5);
    vec2 m = mod(p, vec2(1.25, 0.75));
    vec2 mm = mod(p + 3.0, 2.0);
    vec2 a = abs(p) / 3.0;
    vec2 s = sign(p - 0.3);
    vec3 lo = min(vec3(a, f.x), 0.8);
    vec3 hi = max(vec3(f, a.y), 0.1);
    vec3 cl = clamp(vec3(m, mm.x) * 0.6, 0.05, 0.95);
    vec3 blend = mix(u_tintA, u_tintB, vec3(f.x, f.y, a.x));
    vec2 soft = smoothstep(0.2, 0.8, f);
    vec2 soft2 = smoothstep(vec2(0.0), vec2(2.0, 1.5), mm);
    float checker = mod(cell.x + cell.y + up.x * 0.0, 2.0);
    vec3 c = blend * (0.6 + 0.4 * soft.x * soft.y);
    c += 0.15 * (lo - hi) + 0.1 * cl;
    c *= 0.8 + 0.2 * vec3(s * 0.5 + 0.5, checker);
    c = mix(c, vec3(soft2, 0.5), 0.2);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
