// exercises: GLSL 4.00 common built-ins new in 4.00: fma(a, b, c) on float and vectors, frexp (mantissa in [0.5, 1) and int exponent through an out ivec), ldexp rebuilding the value, genType overloads of each
// pending: E0300 GLSL error: Unknown function 'frexp'
#version 400 core

uniform float scale;
in vec2 uv;
out vec4 fragColor;

void main()
{
    float f1 = fma(uv.x, scale, 0.1);
    vec2 f2 = fma(uv, vec2(0.5), vec2(0.25));
    vec3 f3 = fma(vec3(uv, 0.5), vec3(scale), vec3(0.05));
    vec4 f4 = fma(vec4(uv, uv), vec4(0.3, 0.4, 0.5, 0.6), vec4(0.1));
    int e1;
    float m1 = frexp(uv.x * 10.0, e1);                  // uv.x * 10 = m1 * 2^e1
    ivec3 e3;
    vec3 m3 = frexp(vec3(uv * 4.0, 3.0), e3);
    float r1 = ldexp(m1, e1);                           // uv.x * 10 again
    vec3 r3 = ldexp(m3, e3);
    vec2 l2 = ldexp(vec2(0.75, 0.5), ivec2(-1, 1));     // (0.375, 1.0)

    vec3 col;
    col.r = 0.4 * f1 + 0.3 * f2.x + 0.2 * (r1 * 0.1);
    col.g = 0.3 * f3.y + 0.3 * f4.w + 0.4 * (m1 - 0.5) + 0.05 * float(e1);
    col.b = 0.3 * (m3.x + m3.y) * 0.5 + 0.05 * float(e3.x + e3.y) + 0.1 * r3.z / 3.0 + 0.2 * l2.x;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
