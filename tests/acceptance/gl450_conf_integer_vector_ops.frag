// exercises: GLSL 4.50 integer vectors: ivec and uvec arithmetic (+ - * / component-wise and with scalars), unary minus on ivec, integer abs/sign/min/max/clamp on vectors, mixed-size swizzles of ivec4, conversion ivec -> uvec -> vec, integer equality of whole vectors
#version 450 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

void main()
{
    ivec4 a = ivec4(ivec2(uv * 20.0), 3, -2);
    ivec4 b = a * 2 - ivec4(1, 2, 3, 4);
    ivec4 c = b / ivec4(3, 3, 2, 2);
    ivec4 n = -a;
    ivec4 ab = abs(n) + sign(n) + 1;
    ivec3 mm = min(a.xyz, ivec3(10)) + max(a.wzy, ivec3(0));
    ivec2 cl = clamp(a.yx - 5, ivec2(0), ivec2(8));
    uvec4 u = uvec4(abs(b));
    uvec2 us = u.xy * 3u + u.zw / 2u;
    bool same = a.zw == ivec2(3, -2) && ivec2(c.zw) == ivec2(1, -4);
    vec3 col = vec3(0.0);
    col.r = float(c.x) / 13.0 * 0.5 + float(ab.x) / 20.0 * 0.3 + float(cl.x) / 8.0 * 0.2;
    col.g = float(c.y) / 13.0 * 0.5 + float(mm.y) / 20.0 * 0.3 + float(cl.y) / 8.0 * 0.2;
    col.b = float(us.x % 64u) / 64.0 * 0.4 + float(us.y % 32u) / 32.0 * 0.3 + (same ? 0.2 : 0.9);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
