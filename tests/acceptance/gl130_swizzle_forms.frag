// exercises: GLSL 1.30 swizzles: xyzw, rgba and stpq sets, repeated components in r-values (.xxyy, .bgr), swizzled l-values (v.zx = ..., c.gb += ...), swizzles on ivec/bvec, component access by constant index v[2]
#version 130

in vec4 color;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec4 v = color;
    vec4 a = v.wzyx;
    vec4 b = v.rrgg;
    vec3 c = v.bgr;
    vec2 tc = vec4(uv, 0.25, 0.75).ts;
    vec3 q = vec4(uv, 0.3, 0.9).pqs;
    vec4 w = vec4(0.0);
    w.zx = uv;
    w.yw = c.xy * 0.5;
    w.z += 0.1;
    c.gb += tc * 0.2;
    ivec3 i = ivec3(uv.xyx * 4.0).zyx;
    bvec2 bb = bvec4(true, false, uv.x > 0.5, uv.y > 0.5).wz;
    float comp = v[2] + a[0] * 0.5;
    vec3 col = c * 0.4 + a.xyz * 0.2 + b.xzw * 0.1 + w.xyz * 0.2 + q.zyx * 0.05;
    col += 0.03 * vec3(i) + 0.05 * vec3(bb.xy, comp);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
