// exercises: #version 330 core angle and trigonometry built-ins on float and vecN: radians, degrees, sin, cos, tan, asin, acos, atan(y, x), atan(y_over_x), sinh, cosh, tanh, asinh, acosh, atanh, arguments kept in their domains
#version 330 core
uniform float phase;

in vec2 vUv;
in vec3 vDir;
out vec4 FragColor;

void main()
{
    vec2 p = vUv * 2.0 - 1.0;                       // [-0.9, 0.9]
    float angle = radians(degrees(atan(p.y, p.x + 1.5)));
    vec3 waves = vec3(sin(angle * 2.0 + phase), cos(vec2(p * 3.0)));
    float t = tan(clamp(p.x, -0.9, 0.9));
    vec2 inv = vec2(asin(p.x * 0.9), acos(p.y * 0.9)) / 3.14159265;
    float slope = atan(p.y / (abs(p.x) + 0.5));
    vec3 hyper = vec3(sinh(p.x), cosh(p.y) - 1.0, tanh(p.x * 2.0));
    vec3 arc = vec3(asinh(p.x * 2.0), acosh(1.0 + vDir.y * 2.0), atanh(p.y * 0.8));
    vec3 c = waves * 0.25 + 0.5 + vec3(t, inv) * 0.15 + vec3(slope) * 0.1;
    c += (hyper + arc) * 0.08;
    FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
