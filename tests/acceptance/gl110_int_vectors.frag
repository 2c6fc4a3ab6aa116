// exercises: GLSL 1.10 integer types without bit operations (1.10 has no %, &, |, << on ints): ivec2/ivec3/ivec4 arithmetic, int division and multiplication, ivec comparisons with == and !=, int loop counters, conversion back to float, integer modulo written as a - b * (a / b)
#version 110

uniform int tiles;

varying vec2 uv;
varying vec3 color;

int imod(int a, int b) { return a - b * (a / b); }

void main()
{
    ivec2 cell = ivec2(uv * 6.0);
    ivec4 v = ivec4(cell, cell.yx) * 2 + ivec4(1, 0, 0, 1);
    ivec3 w = ivec3(v.xyz) / 3;
    int parity = imod(cell.x + cell.y, 2);
    int band = imod(v.x + v.w, tiles + 2);
    bool diagonal = cell.x == cell.y;
    bool sameQuad = ivec2(w.xy) != ivec2(0);
    float shade = 0.6 + 0.2 * float(parity) + 0.05 * float(band);
    if (diagonal)
        shade -= 0.15;
    if (sameQuad)
        shade += 0.05;
    gl_FragColor = vec4(color * shade + vec3(float(w.z) * 0.02), 1.0);
}
