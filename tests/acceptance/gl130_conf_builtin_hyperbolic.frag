// exercises: GLSL 1.30 hyperbolic built-ins with every genType overload: sinh, cosh, tanh, asinh, acosh (arguments >= 1), atanh (arguments inside (-1, 1)), identities cosh^2 - sinh^2 = 1 and tanh = sinh / cosh shown as colour
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = uv * 2.0 - 1.0;
    float sh1 = sinh(p.x);
    vec2 sh2 = sinh(p);
    vec3 ch3 = cosh(vec3(p, 0.5));
    vec4 ch4 = cosh(vec4(p, -p));
    float th1 = tanh(p.x * 2.0);
    vec2 th2 = tanh(p * 1.5);
    vec3 th3 = tanh(vec3(p, p.x * p.y));
    vec4 th4 = tanh(vec4(p.yx, 0.3, -0.3));
    float ash1 = asinh(p.x * 2.0);
    vec2 ash2 = asinh(p);
    vec3 ach3 = acosh(vec3(1.0) + vec3(uv, 0.5));
    vec4 ach4 = acosh(vec4(1.0 + uv.x, 1.5, 2.0 + uv.y, 1.25));
    float at1 = atanh(p.x * 0.9);
    vec2 at2 = atanh(p * 0.8);
    vec3 at3 = atanh(vec3(p, 0.1) * 0.7);
    vec4 at4 = atanh(vec4(p, -p) * 0.5);
    float one = ch3.x * ch3.x - sinh(p.x) * sinh(p.x);      // 1

    vec3 col;
    col.r = 0.5 + 0.2 * (sh1 + sh2.y) * 0.5 + 0.1 * (ch3.y + ch4.w - 2.0) + 0.1 * (one - 1.0) * 100.0;
    col.g = 0.5 + 0.1 * (th1 + th2.x + th3.y + th4.z) + 0.1 * (ash1 * 0.5 + ash2.y);
    col.b = 0.2 + 0.15 * (ach3.x + ach3.z * 0.5 + ach4.y * 0.2) + 0.05 * (at1 + at2.y + at3.x + at4.w);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
