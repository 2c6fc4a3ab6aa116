// exercises: GLSL 1.30 bitwise & | ^ ~ on int, uint, ivec2/ivec3 and uvec4, vector op scalar and scalar op vector forms, &= |= ^= compound assignment, ~ of a signed int (two's complement), masks to pick bit fields for a checker and stripe pattern
#version 130

uniform sampler2D tex;
in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 p = ivec2(uv * 32.0);
    int checker = (p.x ^ p.y) & 4;             // 0 or 4
    ivec3 m = ivec3(p.x, p.y, p.x + p.y) & ivec3(7);
    ivec3 o = 8 | m;                           // scalar | vector
    int inv = ~p.x & 31;                       // ~x == -x - 1
    uvec4 u = uvec4(uint(p.x), uint(p.y), 0xF0u, 0x0Fu);
    uvec4 ux = u ^ uvec4(21u);
    uvec4 uo = (u | (u << 1u)) & uvec4(63u);
    uint flags = 0u;
    flags |= 1u;
    flags ^= 3u;                               // 2
    flags &= ~1u;

    vec3 t = texture(tex, uv).rgb;
    vec3 col = t * 0.4;
    col += vec3(float(checker) / 4.0 * 0.2);
    col += vec3(o - 8) / 7.0 * 0.15;
    col.r += float(inv) / 31.0 * 0.15;
    col.g += float(ux.x & 31u) / 31.0 * 0.1 + float(uo.y) / 63.0 * 0.1;
    col.b += float(ux.z + ux.w) / 500.0 * 0.1 + float(flags) * 0.05;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
