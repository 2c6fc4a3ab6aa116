// exercises: GLSL 1.10 vector relational built-ins: lessThan, lessThanEqual, greaterThan, greaterThanEqual on vec and ivec, equal/notEqual on vec, ivec and bvec, any, all, not; bvec to vec conversion constructors
#version 110

uniform vec4 threshold;
uniform int level;

varying vec4 weights;
varying vec2 uv;

void main()
{
    ivec2 cell = ivec2(uv * 3.0);                       // three cells a side
    ivec2 target = ivec2(level, level - 1);
    bvec2 sameCell = equal(cell, target);
    bvec2 otherCell = notEqual(cell, ivec2(0, 2));
    bvec2 before = lessThan(cell, ivec2(2));
    bvec2 atMost = lessThanEqual(cell, ivec2(1, 0));

    bvec4 above = greaterThan(weights, threshold);
    bvec4 atLeast = greaterThanEqual(weights, vec4(0.5));
    bvec4 constLess = lessThan(vec4(0.1, 0.2, 0.3, 0.4), threshold);   // all true
    bvec4 fixedCmp = lessThanEqual(threshold, vec4(1.0));              // all true
    bvec4 flags = equal(bvec4(true, false, true, false), not(bvec4(false, true, false, true)));

    vec3 color = vec3(0.2) + 0.3 * vec3(above.xyz) + 0.2 * vec3(atLeast.yzw);
    if (all(flags) && all(constLess) && all(fixedCmp))
        color += vec3(0.05, 0.1, 0.0);
    if (any(sameCell))
        color.b += 0.2;
    color.r += 0.1 * float(all(otherCell)) + 0.05 * float(any(before));
    color.g += 0.1 * float(any(not(atMost)));
    if (all(equal(bvec2(otherCell.x, true), bvec2(true, !false))))
        color *= 0.9;
    gl_FragColor = vec4(color * (0.7 + 0.3 * uv.y), 1.0);
}
