// exercises: GLSL 1.30 integer division truncating toward zero (7 / 2 == 3, -7 / 2 == -3), % on non-negative operands only (the sign of % with negative operands is undefined), ivec / int and ivec % ivec component-wise, uint / and %, division result converted back to float, int division vs float division of the same values
#version 130

uniform int cells;
in vec2 uv;
out vec4 fragColor;

void main()
{
    int n = cells + 5;                        // 6..8
    int x = int(uv.x * 40.0);                 // 2..37
    int y = int(uv.y * 40.0);
    int q = x / n;
    int r = x % n;
    int neg = (-x) / 4;                       // truncates toward zero
    ivec2 cell = ivec2(x, y) / ivec2(n, 5);
    ivec2 rem = ivec2(x, y) % ivec2(5, n);
    uint ux = uint(x) * 3u;
    uint uq = ux / 7u;
    uint ur = ux % 7u;

    float exact = float(x) / float(n);
    float fracPart = exact - float(q);        // in [0, 1)

    vec3 col;
    col.r = float(q) / 6.0 * 0.5 + float(r) / float(n) * 0.5;
    col.g = float(cell.x + cell.y) / 14.0 * 0.6 + float(rem.x + rem.y) / 14.0 * 0.4;
    col.b = float(-neg) / 10.0 * 0.4 + float(uq) / 16.0 * 0.3 + float(ur) / 7.0 * 0.2 + fracPart * 0.1;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
