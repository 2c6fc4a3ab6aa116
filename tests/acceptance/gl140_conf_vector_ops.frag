// exercises: GLSL 1.40 component-wise vector arithmetic: vec op vec, vec op scalar and scalar op vec for + - * /, unary - and + on vectors, ivec op int and int op ivec, vector == and != (whole-vector, giving one bool), vector * vector as a component-wise product (not a dot product), chained operations with mixed sizes via swizzles
#version 140

uniform vec3 tint;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 a = vec3(uv, 0.5);
    vec3 b = tint;
    vec3 sum = a + b;
    vec3 diff = b - a;
    vec3 prod = a * b;                     // component-wise
    vec3 quot = a / (b + 0.5);
    vec3 sv = 2.0 - a;                     // scalar op vector
    vec3 vs = a / 2.0;
    vec3 sd = 0.5 / (a + 0.5);
    vec3 neg = -a + +b;
    ivec2 ip = ivec2(uv * 10.0);
    ivec2 ia = ip * 2 + 1;
    ivec2 ib = 20 - ip;
    ivec2 ic = ia / ivec2(3, 4);
    bool eq = vec2(1.0, 2.0) * 2.0 == vec2(2.0, 4.0);
    bool ne = a.xy != a.yx;
    vec3 col = 0.2 * sum + 0.2 * diff + 0.3 * prod + 0.2 * quot + 0.05 * sv + 0.1 * vs + 0.1 * sd + 0.05 * neg;
    col.r += float(ia.x + ib.y) / 60.0 * 0.2;
    col.g += float(ic.x + ic.y) / 12.0 * 0.2;
    col.b += (eq ? 0.1 : 0.0) + (ne ? 0.05 : 0.0);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
