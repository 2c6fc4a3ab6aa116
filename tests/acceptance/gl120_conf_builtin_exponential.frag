// exercises: GLSL 1.20 exponential built-ins with every genType overload: pow (positive bases only), exp, log and log2 (positive arguments only), exp2, sqrt (non-negative), inversesqrt (positive); inverse pairs exp/log and exp2/log2 checked against the identity
#version 120

uniform float gamma;
varying vec2 uv;

void main()
{
    float x = uv.x + 0.1;                       // 0.15 .. 1.05: positive
    vec2 v2 = uv + 0.1;
    vec3 v3 = vec3(uv, 0.5) + 0.1;
    vec4 v4 = vec4(uv, uv.yx) + 0.2;
    float p1 = pow(x, gamma);
    vec2 p2 = pow(v2, vec2(2.2));
    vec3 p3 = pow(v3, vec3(1.0 / 2.2));
    vec4 p4 = pow(v4, vec4(0.5, 1.0, 2.0, 3.0));
    float e1 = exp(-x);
    vec2 e2 = exp(v2 - 1.0);
    vec3 e3 = exp2(-v3);
    vec4 e4 = exp2(v4 - 1.5);
    float l1 = log(x);
    vec2 l2 = log(v2);
    vec3 l3 = log2(v3);
    vec4 l4 = log2(v4);
    float s1 = sqrt(x);
    vec2 s2 = sqrt(v2);
    vec3 i3 = inversesqrt(v3);
    vec4 i4 = inversesqrt(v4 + 0.5);
    float back = exp(log(x)) - x + exp2(log2(x)) - x;   // ~0

    vec3 col;
    col.r = 0.5 * p1 + 0.2 * p2.y + 0.2 * p3.z + 0.05 * p4.w + back * 10.0;
    col.g = 0.3 * e1 + 0.2 * e2.x + 0.2 * e3.y + 0.1 * e4.w + 0.05 * (l1 + l2.y) + 0.5;
    col.b = 0.5 + 0.05 * (l3.x + l4.z) + 0.2 * (s1 + s2.y) - 0.1 * (i3.z + i4.x);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
