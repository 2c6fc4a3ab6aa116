// exercises: GLSL 1.30 hyperbolic built-ins sinh, cosh, tanh, asinh, acosh, atanh on float, vec2 and vec3 (acosh only on x >= 1, atanh only inside (-1, 1)), a catenary and a tanh soft-clip
#version 130

uniform float sag;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = uv * 2.0 - 1.0;
    // a hanging chain: y = a cosh(x / a)
    float a = 0.5 + sag;
    float chain = a * cosh(p.x / a) - a - 0.6;
    float line = 1.0 - smoothstep(0.0, 0.08, abs(p.y - chain));

    vec2 sh = sinh(p * 1.5);
    vec3 th = tanh(vec3(p, p.x + p.y) * 2.0);
    float ash = asinh(p.y * 4.0) / asinh(4.0);
    vec2 ach = acosh(vec2(1.0) + abs(p) * 3.0) / acosh(4.0);
    float ath = atanh(p.x * 0.9) / atanh(0.9);

    vec3 col = vec3(0.5) + 0.25 * vec3(th.x, th.y, th.z);
    col += 0.1 * vec3(sh.x, sh.y, ash) / 2.2;
    col.rg = mix(col.rg, ach, 0.3);
    col.b += 0.15 * ath;
    col = mix(col, vec3(1.0, 0.9, 0.2), line);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
