// exercises: GLSL 1.20 swizzle name sets xyzw/rgba/stpq on the same vector, l-value swizzles (v.zx = ..., v.wy = ...), compound assignment through a swizzle (v.yx += w, v.zw *= s, v.xz /= w, v.yw -= w), swizzle of a swizzle (v.zyx.yx), repeated components on the right-hand side only, swizzles of constructors
#version 120

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec4 t = texture2D(tex, uv);
    vec4 v = vec4(uv, 0.25, 0.75);
    v.yx += vec2(0.1, 0.2);           // x += 0.2, y += 0.1
    v.zw *= 0.5;
    v.xz /= vec2(2.0, 0.5);
    v.yw -= vec2(0.05, 0.125);
    vec4 c = vec4(0.0);
    c.zx = v.xy;                      // c.z = v.x, c.x = v.y
    c.wy = t.rg;
    vec3 s = v.stp * 0.5 + t.bgr * 0.5;
    vec2 back = v.zyx.yx;             // (v.y, v.z)
    vec4 rep = v.xxyy + t.rrgg * 0.25;
    c.g += vec3(uv, 0.5).zyx.x * 0.2;
    vec3 col = vec3(c.x + back.y, c.y * 0.5 + rep.z * 0.3, c.z + s.b * 0.3) * 0.7 + vec3(rep.w * 0.1, c.w * 0.2, s.r * 0.2);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
