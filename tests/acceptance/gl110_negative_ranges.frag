// exercises: GLSL 1.10 common and trigonometric built-ins on negative arguments: mod(x, y) = x - y * floor(x / y) for negative x and negative y, floor/ceil/fract of negatives, sign and abs of negatives, int() truncation toward zero, atan(y, x) in the second quadrant, min/max/clamp across zero
#version 110

varying vec2 uv;
varying vec3 color;

void main()
{
    float x = -uv.x * 3.0 - 0.1;                  // -0.25 .. -2.95
    float m1 = mod(x, 1.5) / 1.5;                 // in [0, 1): GLSL's floored modulo
    float m2 = mod(uv.y * 2.0, -1.25) / -1.25;    // result has the sign of y: in (-1.25, 0]
    float f = fract(x);                           // x - floor(x), in [0, 1)
    float fl = floor(x) / -3.0;
    float ce = ceil(x) / -3.0;
    float sg = sign(x) * -0.5;                    // 0.5
    float t = float(int(x)) / -3.0;               // toward zero: -2.5 -> -2
    float ang = atan(uv.y + 0.1, -(uv.x + 0.1)) / 3.14159265;   // x < 0, y > 0: (0.5, 1)
    float cl = clamp(x + 1.5, -0.5, 0.5) + 0.5;
    float mn = min(x, -1.0) / -3.0;
    float mx = max(x, -1.0) / -1.0;
    vec3 outColor = color * 0.3;
    outColor += 0.2 * vec3(m1, m2, f) + 0.1 * vec3(fl, ce, t) + 0.1 * vec3(sg, ang, cl) + 0.1 * vec3(mn, mx, abs(x) / 3.0);
    gl_FragColor = vec4(clamp(outColor, 0.0, 1.0), 1.0);
}
