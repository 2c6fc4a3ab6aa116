// exercises: GLSL 1.10 vector constructors of every shape: vecN(scalar) replication, vec4(vec2, vec2), vec4(float, vec3), vec4(vec3, float), vec3(vec4) dropping components, vec2(vec3), vec4(mat2) from a matrix's columns, vec2(bool)/vec3(int) conversions, bvec3(vec3) and ivec2(vec2) truncation, constructors with more components than needed from the last argument
#version 110

uniform vec4 tint;
varying vec2 uv;

void main()
{
    vec4 a = vec4(uv.x);                       // replicated
    vec4 b = vec4(uv, vec2(0.25, 0.5));
    vec4 c = vec4(uv.y, vec3(0.1, 0.2, 0.3));
    vec4 d = vec4(vec3(uv, 0.4), 0.9);
    vec3 e = vec3(tint);                       // drops w
    vec2 f = vec2(d.zwx);                      // drops the third
    vec4 g = vec4(mat2(uv.x, uv.y, 0.6, 0.7)); // columns in order
    vec3 h = vec3(vec2(uv.y, uv.x), tint);     // only tint.x is used of tint
    vec2 bools = vec2(bvec2(uv.x > 0.5, true));
    vec3 ints = vec3(ivec3(3, 2, 1)) / 4.0;
    bvec3 nz = bvec3(vec3(uv.x - 0.5, 0.0, 1.0));
    ivec2 tr = ivec2(vec2(2.7, 1.2) * 1.0);     // truncated to 2, 1

    vec3 col = vec3(0.0);
    col += 0.15 * (a.xyz + b.xzw + c.yzw + d.xyz);
    col += 0.2 * e + 0.1 * vec3(f, g.w);
    col.r += 0.1 * g.y + 0.05 * h.z;
    col.g += 0.1 * bools.x * bools.y + 0.05 * ints.y;
    col.b += (nz.x ? 0.1 : 0.0) + (nz.y ? 0.5 : 0.0) + (nz.z ? 0.05 : 0.0) + 0.05 * float(tr.x - tr.y);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
