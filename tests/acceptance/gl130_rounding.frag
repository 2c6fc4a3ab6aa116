// exercises: GLSL 1.30 common built-ins floor, ceil, trunc, round, roundEven, fract, mod(vec, float), mod(vec, vec), sign, abs on float and vec arguments, a posterize and a banded ramp
#version 130

uniform float levels;

in vec2 uv;
in vec3 baseColor;
out vec4 fragColor;

void main()
{
    vec2 p = uv * 2.0 - 1.0;
    float n = 3.0 + floor(levels * 4.0);            // 4 .. 6 bands
    vec3 posterized = floor(baseColor * n + 0.25) / n;
    vec2 c = ceil(p * 2.3) / 3.0;
    vec2 t = trunc(p * 2.7) / 3.0;                  // towards zero: differs from floor below 0
    float r = round(p.x * 3.3) / 4.0;
    float re = roundEven(p.y * 3.3) / 4.0;
    vec2 f = fract(uv * 2.5);
    vec2 m1 = mod(uv * 5.0, 1.7) / 1.7;
    vec2 m2 = mod(vec2(p.x, p.y) + 2.0, vec2(0.9, 1.3));
    vec2 sg = sign(p) * 0.5 + 0.5;
    vec2 ab = abs(p);

    vec3 col = posterized * 0.5;
    col.r += 0.12 * (c.x + t.y) + 0.1 * f.x;
    col.g += 0.12 * (r + re) + 0.1 * m1.y + 0.05 * m2.x;
    col.b += 0.1 * (sg.x + sg.y) * ab.x + 0.1 * f.y + 0.05 * m2.y;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
