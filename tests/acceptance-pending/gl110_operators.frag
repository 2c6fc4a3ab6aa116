// exercises: GLSL 1.10 operators: pre/post increment and decrement, compound assignment (+=, -=, *=, /=) on scalars, vectors and matrices, ?: selection, the comma operator, logical && || ^^ and !, unary minus, relational chains, operator precedence, int division
// pending: E0300 the legalizer drops the parentheses of a comma expression in an initialiser: `float comma = (t *= 0.8, t + 0.1);` becomes `float comma = t *= 0.8, t + 0.1;` (naga: Variable already declared: t)
#version 110

uniform int steps;
uniform bool invert;

varying vec2 uv;
varying vec3 color;

void main()
{
    int i = steps;
    int a = i++;            // a = steps, i = steps + 1
    int b = ++i;            // b = steps + 2
    int c = i--;            // c = steps + 2
    int d = --i;            // d = steps
    int q = (b * 7) / 3;    // integer division of non-negative values

    vec3 v = color;
    v *= 0.9;
    v += vec3(0.05);
    v -= vec3(0.02, 0.0, 0.01);
    v /= 1.1;
    mat2 m = mat2(1.0);
    m *= 0.5;
    m += mat2(0.25);

    float t = (uv.x > 0.5) ? uv.x : 1.0 - uv.x;
    float comma = (t *= 0.8, t + 0.1);
    bool left = uv.x < 0.4;
    bool low = uv.y < 0.6;
    bool xor = left ^^ low;
    bool both = left && !low || invert && false;

    float k = -float(a - d) + 2.0 * float(c - b) + float(q) * 0.05 - 3.0 * 2.0 / 4.0 + 1.5;
    vec3 outColor = v * (0.7 + 0.3 * comma) + vec3(0.1 * (m * uv), 0.0);
    if (xor)
        outColor.b += 0.1;
    if (both)
        outColor.r -= 0.1;
    gl_FragColor = vec4(clamp(outColor + vec3(0.05 * k), 0.0, 1.0), 1.0);
}
