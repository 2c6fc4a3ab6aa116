// exercises: GLSL 1.10 user functions: in, out, inout and const in parameters, overloads by parameter type (float/vec2/vec3), a prototype before the definition, void functions, early return, array parameters
// pending: E0300 a `const in` parameter qualifier (GLSL 1.10 section 6.1.1) reaches naga unchanged: Expected Void, Struct or a type, found In
#version 110

uniform float strength;

varying vec3 normal;
varying vec2 uv;

float luma(vec3 c);                     // prototype: defined after main

float weight(float x) { return x * x; }
float weight(vec2 x) { return dot(x, x); }
float weight(vec3 x) { return dot(x, vec3(0.3, 0.5, 0.2)); }

void splitColor(in vec3 c, out float hi, out float lo)
{
    hi = max(max(c.r, c.g), c.b);
    lo = min(min(c.r, c.g), c.b);
}

void brighten(inout vec3 c, const in float by)
{
    c += vec3(by);
    if (by <= 0.0)
        return;
    c = min(c, vec3(1.0));
}

float sum3(float v[3])
{
    return v[0] + v[1] + v[2];
}

void main()
{
    vec3 c = normal * 0.8;
    float hi, lo;
    splitColor(c, hi, lo);
    brighten(c, 0.1 * strength);

    float taps[3];
    taps[0] = weight(uv.x);
    taps[1] = weight(uv);
    taps[2] = weight(c);
    float w = sum3(taps) / 3.0;

    gl_FragColor = vec4(c * (0.6 + 0.4 * w), 1.0) * vec4(vec3(0.7 + 0.3 * (hi - lo)), 1.0)
                 + vec4(vec3(0.1 * luma(c)), 0.0);
}

float luma(vec3 c)
{
    return dot(c, vec3(0.299, 0.587, 0.114));
}
