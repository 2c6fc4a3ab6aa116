// exercises: #version 400 core exponential built-ins (pow, exp, log, exp2, log2, sqrt, inversesqrt on positive arguments) and common ones on float/vec/int/uint: abs, sign, floor, trunc, round, roundEven, ceil, fract, mod(vec, float), mod(vec, vec), min, max, clamp with scalar bounds, mix(vec, vec, bvec), step, smoothstep
#version 400 core
uniform sampler2D baseMap;
uniform float gain;

in vec2 vUv;
in vec3 vColor;
out vec4 FragColor;

void main()
{
    vec3 base = texture(baseMap, vUv).rgb + 0.05;
    vec3 e = pow(base, vec3(1.2)) * 0.4 + exp(-base) * 0.2 + log(base + 1.0) * 0.2;
    vec3 e2 = exp2(-base) * 0.3 + log2(base + 1.0) * 0.3 + sqrt(base) * 0.2 + inversesqrt(base + 1.0) * 0.1;

    vec2 p = vUv * 7.0 - 3.3;
    vec2 cells = floor(p) + trunc(p) - ceil(p) + round(p * 0.9) - roundEven(p * 1.1);
    vec2 waves = fract(p) * 0.5 + mod(p, 1.5) * 0.2 + mod(p, vec2(2.0, 2.5)) * 0.1;
    vec3 a = abs(vColor - 0.5) * sign(vColor - 0.4);
    ivec2 ip = ivec2(floor(p));
    int ia = abs(ip.x) + max(ip.y, -1) - min(ip.x, 2) + clamp(ip.y, -2, 2) + sign(ip.x);
    uint ua = max(uint(abs(ip.x)), 2u) + min(uint(abs(ip.y)), 1u) + clamp(uint(ia + 10), 5u, 12u);

    bvec3 pick = bvec3(gain > 0.5, gain < 0.5, true);
    vec3 chosen = mix(e, e2, pick);
    float s = step(0.3, vColor.r) * 0.1 + smoothstep(0.2, 0.8, vColor.g);
    vec3 c = chosen + a * 0.2 + vec3(cells * 0.02, float(ia) * 0.02 + float(ua) * 0.01);
    c += vec3(waves, s) * 0.2;
    FragColor = vec4(clamp(min(c, vec3(1.0)), vec3(0.0), max(vec3(gain), vec3(0.9))), 1.0);
}
