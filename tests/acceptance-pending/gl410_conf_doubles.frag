// exercises: GLSL 4.10 double-precision types: double, dvec2, dvec3, dmat2, lf literal suffix, double arithmetic and built-ins (sqrt, abs, floor, dot, length on doubles), conversion float <-> double, the result converted back to float for the output
// pending: E0300 GLSL error: NotSupported64BitLiteral (and double types)
#version 410 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

void main()
{
    double x = double(uv.x);
    dvec2 p = dvec2(uv) * 2.0lf - 1.0lf;
    dvec3 v = dvec3(p, 0.5lf);
    dmat2 m = dmat2(0.8lf, 0.6lf, -0.6lf, 0.8lf);
    dvec2 r = m * p;
    double l = length(v);
    double s = sqrt(x + 0.25lf);
    double f = floor(x * 4.0lf) / 4.0lf;
    double d = dot(r, r) + abs(p.x);
    vec3 col = vec3(float(s) * 0.6, float(f) * 0.5 + float(l) * 0.2, float(d) * 0.3);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
