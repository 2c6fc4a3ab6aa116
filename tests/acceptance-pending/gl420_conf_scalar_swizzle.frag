// exercises: GLSL 4.20 swizzles on scalars (f.x, f.xx, f.xxx, f.xxxx, also on a parenthesised literal and a function result), the .r/.s name sets on a scalar, swizzle of a scalar expression used in vector arithmetic
// pending: E0300 GLSL error: Can't lookup field on this type "xx" (swizzles of scalars)
#version 420 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

void main()
{
    float f = uv.x;
    vec2 a = f.xx;
    vec3 b = uv.y.xxx * 0.5;
    vec4 c = (0.25).xxxx;
    vec3 g = luma(vec3(uv, 0.5)).rrr;
    float s = f.s + f.x * 0.0;
    vec3 col = vec3(a.x * 0.5, a.y * b.y, b.z) + c.xyz * 0.5 + g * 0.3 + vec3(s * 0.1);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
