// exercises: GLSL 4.00 fma(a, b, c) on float, vec2, vec3 and vec4, ldexp on float and vectors with int and ivec exponents (positive and negative), ldexp as an exact power-of-two scale compared with multiplication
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
    float l1 = ldexp(uv.x, -1);                         // uv.x / 2
    vec2 l2 = ldexp(vec2(0.75, 0.5), ivec2(-1, 1));     // (0.375, 1.0)
    vec3 l3 = ldexp(vec3(uv, 0.3), ivec3(1, -2, 0));
    vec4 l4 = ldexp(vec4(uv.yx, 0.1, 0.2), ivec4(0, 1, 2, -1));
    bool exact = l1 == uv.x * 0.5 && l3.x == uv.x * 2.0;
    vec3 col;
    col.r = 0.4 * f1 + 0.3 * f2.x + 0.3 * l1;
    col.g = 0.3 * f3.y + 0.3 * f4.w + 0.2 * l2.x + 0.2 * l3.y;
    col.b = 0.2 * l4.x + 0.2 * l4.y + 0.2 * l4.z + 0.2 * l2.y * uv.y;
    fragColor = vec4(exact ? clamp(col, 0.0, 1.0) : vec3(1.0, 0.0, 1.0), 1.0);
}
