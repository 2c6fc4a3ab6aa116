// exercises: GLSL 1.10 swizzles: xyzw, rgba and stpq name sets, repeated components (.xxx, .rrgg), reordering, swizzles of swizzles, swizzled l-values (v.zx = ..., c.gb += ...), swizzles on constructor results and on scalars promoted to vectors
#version 110

uniform vec4 tint;

varying vec4 color;
varying vec2 uv;

void main()
{
    vec4 c = color;
    vec3 bgr = c.bgr;                    // reorder
    vec2 st = uv.st;                     // texture-coordinate names
    vec4 pq = vec4(st, uv.ts).stpq;
    vec3 grey = c.ggg;                   // repeat
    vec4 spread = tint.xxyy;

    vec4 w = vec4(0.0);
    w.zx = st;                           // write mask, reordered
    w.yw = c.ar;
    c.gb += vec2(0.1, -0.05);
    c.r *= 0.9;

    vec3 chained = c.wzyx.xzy.yxz;       // swizzle of swizzle of swizzle
    float s = vec3(0.2, 0.4, 0.6).z;     // on a constructor
    vec2 dup = vec2(uv.x).yx;

    vec3 outColor = 0.3 * c.rgb + 0.15 * bgr + 0.1 * grey + 0.1 * w.xyz + 0.1 * chained;
    outColor += 0.1 * vec3(pq.pq, spread.z) * s + vec3(0.05 * dup.y);
    gl_FragColor = vec4(clamp(outColor, 0.0, 1.0), c.a * 0.5 + 0.5);
}
