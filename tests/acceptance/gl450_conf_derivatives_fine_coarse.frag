// exercises: GLSL 4.50 dFdxFine, dFdyFine, dFdxCoarse, dFdyCoarse, fwidthFine, fwidthCoarse on float and vector overloads, in uniform control flow, on linear functions of the varyings (where fine and coarse agree)
#version 450 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

void main()
{
    vec2 s = uv * vec2(3.0, 2.0);
    float fx = dFdxFine(s.x);
    vec2 fy = dFdyFine(s);
    vec3 cx = dFdxCoarse(vec3(s, s.x + s.y));
    vec4 cy = dFdyCoarse(vec4(s, s * 0.5));
    float wf = fwidthFine(s.x + s.y);
    vec2 wc = fwidthCoarse(s);
    vec3 col = vec3(0.2);
    col.r += 4.0 * abs(fx) + 4.0 * abs(cx.z);
    col.g += 4.0 * length(fy) + 4.0 * length(cy);
    col.b += 4.0 * (wf + wc.x + wc.y);
    col *= 0.5 + 0.5 * uv.x;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
