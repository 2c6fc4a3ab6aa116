// exercises: #version 460 core functions: in, out, inout and const in parameters, overloads by parameter type (float/vec2/vec3), an array parameter with a sized type, a struct returned by value, a forward declaration (prototype) before main, early return, a void helper writing through out
// pending: E0300 GLSL error: Expected Void, Struct or a type, found In: the `const in` parameter qualifier pair (plain `const` compiles)
#version 460 core
layout(binding = 0) uniform sampler2D baseMap;
uniform float weight;

in vec2 vUv;
in vec3 vNormal;
layout(location = 0) out vec4 FragColor;

struct Shade {
    vec3 color;
    float alpha;
};

float luminance(vec3 c);                      // prototype
float remap(float x) { return x * 0.5 + 0.25; }
vec2 remap(vec2 x) { return x * 0.5 + 0.25; }
vec3 remap(vec3 x) { return x * 0.5 + 0.25; }

void splitColor(in vec3 c, out float l, out vec3 chroma)
{
    l = luminance(c);
    chroma = c - vec3(l);
}

void accumulate(inout vec3 sum, const in vec3 value, float w)
{
    sum += value * w;
}

float average(float values[4])
{
    float s = 0.0;
    for (int i = 0; i < 4; ++i)
        s += values[i];
    return s * 0.25;
}

Shade makeShade(vec3 c, float a)
{
    if (a <= 0.0)
        return Shade(vec3(0.0), 1.0);
    return Shade(c, a);
}

void main()
{
    vec3 c = texture(baseMap, vUv).rgb;
    float l;
    vec3 chroma;
    splitColor(c, l, chroma);
    vec3 sum = vec3(0.0);
    accumulate(sum, remap(c), 0.5);
    accumulate(sum, vec3(remap(vUv), remap(l)), 0.3);
    float values[4] = float[4](vNormal.x, vNormal.y, vNormal.z, weight);
    Shade s = makeShade(sum + chroma * 0.5, average(values) + 0.1);
    FragColor = vec4(s.color, 1.0) * vec4(vec3(0.6 + 0.4 * s.alpha), 1.0);
}

float luminance(vec3 c)
{
    return dot(c, vec3(0.2126, 0.7152, 0.0722));
}
