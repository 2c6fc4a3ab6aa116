// exercises: GLSL 1.30 min/max/clamp on float, vec, int, ivec, uint and uvec (scalar and vector bounds), step and smoothstep with vector edges, mix(vec, vec, float) and mix(vec, vec, vec)
#version 130

uniform int lo;
uniform uint hi;
uniform vec3 edge;

in vec2 uv;
in vec3 tint;
out vec4 fragColor;

void main()
{
    ivec2 cell = ivec2(uv * 10.0);                   // 0..9
    ivec2 ci = clamp(cell, ivec2(lo), ivec2(7));
    int mi = min(cell.x, cell.y);
    int ma = max(cell.x - lo, 0);
    uvec2 uc = uvec2(cell);
    uvec2 uclamped = clamp(uc, 2u, hi + 5u);
    uint umin = min(uc.x, uc.y + 1u);
    uvec2 umax = max(uc, uvec2(4u, 3u));

    vec3 v = tint;
    vec3 fc = clamp(v * 1.5 - 0.2, vec3(0.1), vec3(0.9));
    float fm = min(v.r, v.g) + max(v.b, 0.2);
    vec3 st = step(edge, v);
    vec3 sm = smoothstep(edge - 0.2, edge + 0.2, v);
    vec3 mixed = mix(fc, sm, 0.4);
    vec3 mixedv = mix(mixed, vec3(1.0) - mixed, vec3(uv, 0.3));

    vec3 col = mixedv * 0.6 + 0.1 * st;
    col.r += 0.02 * float(ci.x + mi);
    col.g += 0.02 * float(ma) + 0.02 * float(uclamped.x);
    col.b += 0.01 * float(umin) + 0.01 * float(umax.y) + 0.1 * fm;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
