// exercises: GLSL 1.30 operators: pre/post ++ and -- on ints and floats, compound assignments += -= *= /= %= <<= >>= &= |= ^=, the comma operator, nested ternaries, logical ^^ (xor), && and || short-circuit, unary minus and !, vector * scalar and scalar / vector, precedence without parentheses
// pending: E0300 GLSL error: Variable already declared: g (a parenthesised comma expression in an initialiser, `float h = (g, g * 0.5);`, is read as a second declarator)
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    int i = int(uv.x * 10.0);               // 0..9
    int j = i++;                            // j = old i
    int k = --i;                            // back to old i - 0
    k += 3; k -= 1; k *= 2; k /= 3; k %= 5;
    uint bits = uint(j) + 1u;
    bits <<= 2u; bits |= 1u; bits ^= 6u; bits &= 31u; bits >>= 1u;
    float f = uv.y;
    float g = f++;
    f--;
    f *= 2.0; f /= 4.0; f += 0.25; f -= 0.125;
    float h = (g += 0.1, g * 0.5);          // comma: the last operand
    bool a = uv.x > 0.3, b = uv.y > 0.6;
    bool x = a ^^ b;
    bool both = a && !b || b && uv.x < 0.2;
    float sel = uv.x < 0.25 ? 0.2 : uv.x < 0.5 ? 0.4 : uv.x < 0.75 ? 0.6 : 0.8;
    vec2 v = -uv * 0.5 + 1.0 - 0.25 / vec2(2.0, 4.0);
    vec3 c = vec3(float(k) / 5.0, float(bits) / 16.0, f) * 0.5
           + vec3(h, sel, v.x * v.y) * 0.4
           + (x ? 0.05 : 0.0) + (both ? 0.05 : 0.0);
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
