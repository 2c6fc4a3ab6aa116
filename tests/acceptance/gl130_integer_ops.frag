// exercises: GLSL 1.30 integer arithmetic on int, ivec2 and uint: + - * / % (non-negative operands), bitwise & | ^ ~, shifts << >> by small constants and by ints, uint literals 3u and 0x0Fu, int()/uint()/float() conversions, a checkerboard and a bit-pattern from cell coordinates
#version 130

uniform int cells;

in vec2 texCoord;
out vec4 fragColor;

void main()
{
    ivec2 cell = ivec2(texCoord * 8.0);              // 0..7
    int checker = (cell.x + cell.y) % 2;
    int xorPattern = (cell.x ^ cell.y) & 7;
    int orBits = (cell.x | (cell.y << 1)) & 0xF;
    int notBits = ~cell.x & 7;                       // complement, masked back to 0..7
    ivec2 halfCell = cell / 2;
    ivec2 prod = cell * ivec2(3, 5) - ivec2(cells);

    uint u = uint(cell.x) * 3u + uint(cell.y);
    uint word = (u << 4u) | (uint(orBits) & 0x0Fu);
    uint low = word & 15u;
    uint high = word >> 4u;
    uint rot = ((high << 2u) | (high >> 3u)) % 17u;

    vec3 col;
    col.r = 0.2 + 0.4 * float(checker) + 0.05 * float(xorPattern);
    col.g = 0.1 + 0.05 * float(low) + 0.02 * float(notBits);
    col.b = float(rot) / 17.0 * 0.6 + 0.03 * float(halfCell.x + halfCell.y) + 0.005 * float(prod.x + prod.y);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
