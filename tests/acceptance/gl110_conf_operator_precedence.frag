// exercises: GLSL 1.10 operator precedence and associativity: left-associative - and / chains, unary minus binding tighter than *, * over +, relational over equality over && over ^^ over ||, right-associative ?: and =, parenthesised overrides
#version 110

uniform float bias;
varying vec2 uv;

void main()
{
    float a = uv.x + 1.0;
    float b = uv.y + 0.5;
    float c = bias + 0.25;

    // a - b - c is (a - b) - c, a / b / c is (a / b) / c
    float sub = a - b - c;
    float div = a / b / c;
    // -a * b is (-a) * b; a + b * c is a + (b * c)
    float mul = -a * b + a + b * c;
    // a = b = c assigns right to left
    float x, y;
    x = y = sub * 0.5;
    // && binds tighter than ||, ^^ between them; relational before equality
    bool p = a > b == c < a || b > a && c > b ^^ a < 1.25;
    // ?: is right-associative: t1 ? A : (t2 ? B : C)
    float sel = uv.x < 0.33 ? 0.2 : uv.x < 0.66 ? 0.5 : 0.8;

    vec3 col;
    col.r = clamp(0.5 + 0.5 * (sub - (a - (b - c))), 0.0, 1.0);
    col.g = clamp(div / (a / (b * c)) * 0.5 + 0.25 * mul - 0.1, 0.0, 1.0);
    col.b = clamp(0.3 * (x + y) + 0.5 + (p ? 0.15 : -0.15) * sel, 0.0, 1.0);
    gl_FragColor = vec4(col, 1.0);
}
