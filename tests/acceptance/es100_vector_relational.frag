// exercises: ES 1.00 vector relational built-ins on vec and ivec: lessThan, lessThanEqual, greaterThan, greaterThanEqual, equal, notEqual, any, all, not; bvec constructors and bvec -> vec conversion, ivec from vec
#version 100
precision mediump float;

uniform vec4 u_bounds;
uniform sampler2D u_tex;

varying vec2 v_uv;

void main()
{
    vec2 p = v_uv;
    bvec2 above = greaterThan(p, u_bounds.xy * 0.5);
    bvec2 below = lessThan(p, u_bounds.zw + 0.2);
    bvec2 ge = greaterThanEqual(p, vec2(0.25));
    bvec2 le = lessThanEqual(p, vec2(0.75));
    ivec2 cell = ivec2(p * 4.0);
    bvec2 sameCell = equal(cell, ivec2(1, 2));
    bvec2 diff = notEqual(cell, ivec2(2, 2));
    bvec4 inside = bvec4(all(ge), all(le), any(above), all(not(below)));
    vec4 mask = vec4(inside);
    vec3 base = texture2D(u_tex, p).rgb;
    vec3 c = base * (0.5 + 0.5 * mask.x * mask.y);
    c += 0.2 * vec3(mask.z, mask.w, float(any(sameCell)));
    c *= vec3(diff.x ? 1.0 : 0.7, diff.y ? 1.0 : 0.8, 1.0);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
