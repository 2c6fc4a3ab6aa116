// exercises: GLSL 4.00 precise qualifier on a local, on an out parameter, on an existing variable by re-declaration (precise x;), fma-friendly a * b + c expressions whose evaluation order precise fixes
// pending: E0010 GLSL syntax error: unexpected `;`, expected a `{` (precise x; re-declaration; a precise local is also refused: Unknown variable: precise)
#version 400 core

uniform float weight;
in vec2 uv;
out vec4 fragColor;

void lerpPrecise(float a, float b, float t, precise out float r)
{
    r = a * (1.0 - t) + b * t;
}

void main()
{
    precise float area = uv.x * uv.y + uv.x * 0.25;
    float edge = uv.x * weight + uv.y;
    precise edge;
    float r;
    lerpPrecise(0.2, 0.9, uv.y, r);
    precise vec3 c = vec3(area, edge * 0.5, r) * 0.8 + vec3(0.1);
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
