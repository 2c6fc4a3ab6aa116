// exercises: GLSL 1.30 common built-ins on integers: abs(int), abs(ivec2), sign(int), sign(ivec3), min/max(ivec, int), clamp(int, int, int), integer division and % on non-negative values, ivec comparisons with == and !=, int-to-float for shading
#version 130

uniform int pivot;

in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 cell = ivec2(uv * 12.0) - 6;                // -6..5
    ivec2 dist = abs(cell);
    int s = sign(cell.x);
    ivec3 sg = sign(ivec3(cell, cell.x * cell.y));
    int manhattan = dist.x + dist.y;
    int ring = clamp(manhattan - pivot, 0, 6);
    ivec2 lo = min(dist, 3);
    ivec2 hi = max(cell, ivec2(-2));
    int q = manhattan / 3;
    int r = manhattan % 3;
    bool diag = dist.x == dist.y;
    bool off = cell != ivec2(0);
    vec3 c = vec3(float(ring) / 6.0, float(q) / 4.0, float(r) / 2.0) * 0.6;
    c += 0.05 * vec3(sg + 1) + 0.03 * float(s + 1) + 0.02 * vec3(lo, hi.x + hi.y);
    if (diag && off)
        c += 0.15;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
