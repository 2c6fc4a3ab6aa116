// exercises: GLSL 1.20 swizzle assignments whose right-hand side reads the same vector: v.xy = v.yx swaps (the right side is read before any write), v.xyz = v.zxy rotates, v.wz = v.xy, whole-vector v = v.wzyx, a matrix column assigned from another column of the same matrix then that column overwritten
#version 120

varying vec2 uv;

void main()
{
    vec4 v = vec4(uv, 0.25, 0.75);
    v.xy = v.yx;                   // (uv.y, uv.x, 0.25, 0.75)
    vec4 a = v;
    v.xyz = v.zxy;                 // (0.25, uv.y, uv.x, 0.75)
    vec4 b = v;
    v.wz = v.xy;                   // (0.25, uv.y, uv.y, 0.25)
    vec4 c = v;
    v = v.wzyx;                    // (0.25, uv.y, uv.y, 0.25)
    mat2 m = mat2(uv.x, 0.1, 0.2, uv.y);
    m[1] = m[0];
    m[0] = vec2(m[1].y, m[1].x);   // (0.1, uv.x)
    vec3 col;
    col.r = a.x * 0.6 + b.z * 0.3 + c.w * 0.2;
    col.g = a.y * 0.3 + b.y * 0.3 + c.z * 0.3 + v.x * 0.2;
    col.b = m[0].y * 0.5 + m[1].x * 0.3 + m[0].x;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
