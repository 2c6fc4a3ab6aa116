// exercises: GLSL 1.30 int(float) and ivec(vec) truncation toward zero for negative values (int(-1.7) == -1), uint(float) of positives, float(int)/float(uint), int(uint) and uint(int) of in-range values, implicit int -> float in mixed arithmetic (1.20+), round/floor/ceil/trunc versus int() conversion, int(bool)/uint(bool)
#version 130

uniform float offset;
in vec2 uv;
out vec4 fragColor;

void main()
{
    float s = uv.x * 8.0 - 4.0;               // -3.6 .. 3.6
    int t = int(s);                           // toward zero
    int f = int(floor(s));
    int c = int(ceil(s));
    ivec2 iv = ivec2(vec2(s, -s) * 0.75);
    uint u = uint(uv.y * 9.0);
    int fromU = int(u);
    uint fromI = uint(abs(t));
    float mixed = 2 * uv.x + float(u) / 9.0;  // 2 is converted to 2.0
    int bi = int(uv.y > 0.5) + int(true);
    uint bu = uint(false) + uint(offset > 0.0);

    vec3 col;
    col.r = float(t + 4) / 8.0 * 0.6 + float(c - f) * 0.2 + float(iv.x - iv.y + 6) / 12.0 * 0.2;
    col.g = float(fromU) / 9.0 * 0.5 + float(fromI) / 4.0 * 0.3 + float(bu) * 0.2;
    col.b = mixed * 0.3 + float(bi) * 0.15 + 0.1 * (trunc(s) - float(t) + 1.0);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
