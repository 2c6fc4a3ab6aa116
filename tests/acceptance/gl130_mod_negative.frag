// exercises: GLSL 1.30 mod() on negative operands (x - y * floor(x / y): the result takes the divisor's sign, unlike C's fmod), fract() of negative values, floor/ceil of negatives, a tiled pattern continued across the origin
#version 130

uniform float tile;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = (uv - 0.5) * 4.0;                    // -2 .. 2
    vec2 m = mod(p, 0.7 + tile * 0.4);            // in [0, y): never negative
    float mneg = mod(p.x, -1.1);                  // in (-1.1, 0]
    vec2 f = fract(p * 0.8);
    vec2 fl = floor(p) * 0.125 + 0.5;
    vec2 ce = ceil(p) * 0.125 + 0.5;
    vec3 c = vec3(m / (0.7 + tile * 0.4), -mneg / 1.1) * 0.7
           + vec3(f, fl.x) * 0.15 + vec3(ce.y, fl.y, ce.x) * 0.15;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
