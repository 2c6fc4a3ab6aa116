// exercises: GLSL 1.30 uint arithmetic above 2^31 (well defined for uint, unlike int overflow): large uint literals (3000000000u), multiplication wrapping modulo 2^32, / and % on large values, uint(float) of values above 2^31, comparisons of large uints, a multiplicative hash of the cell index
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    uvec2 cell = uvec2(uv * 8.0);               // 0..7
    uint idx = cell.y * 8u + cell.x;
    uint big = 3000000000u;
    uint h = idx * 2654435761u;                 // Knuth's multiplicative hash, wraps mod 2^32
    uint top = h >> 29u;                        // 0..7
    uint q = big / (idx + 1u);
    uint r = big % (idx + 7u);
    uint fromFloat = uint(3.5e9);               // above 2^31, below 2^32
    bool above = h > 2147483648u;
    vec3 c = vec3(float(top) / 7.0,
                  float(q >> 26u) / 64.0,
                  float(r) / float(idx + 7u)) * 0.7;
    c += above ? 0.1 : 0.0;
    c += float(fromFloat / 1000000000u) * 0.05;   // 3 * 0.05
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
