// exercises: #version 420 core vector relational built-ins on vec, ivec, uvec and bvec: lessThan, lessThanEqual, greaterThan, greaterThanEqual, equal, notEqual, any, all, not, bvec to vec conversions, == and != on whole vectors
#version 420 core
layout(binding = 0) uniform sampler2D maskMap;
uniform vec3 threshold;

in vec2 vUv;
in vec3 vColor;
out vec4 FragColor;

void main()
{
    vec3 m = texture(maskMap, vUv).rgb;
    bvec3 below = lessThan(m, threshold);
    bvec3 atMost = lessThanEqual(vColor, vec3(0.5));
    bvec3 above = greaterThan(vColor, threshold);
    bvec3 atLeast = greaterThanEqual(m, vec3(0.25));
    ivec2 cell = ivec2(vUv * 4.0);
    bvec2 sameCell = equal(cell, ivec2(1, 2));
    uvec2 ucell = uvec2(cell);
    bvec2 otherCell = notEqual(ucell, uvec2(3u));
    bvec2 flags = equal(bvec2(any(below), all(atLeast)), bvec2(true, false));

    vec3 c = vec3(below) * 0.25 + vec3(not(atMost)) * 0.2 + vec3(above) * 0.15 + m * 0.3;
    c.rg += vec2(sameCell) * 0.1 + vec2(otherCell) * 0.05;
    c.b += float(flags.x) * 0.05 + float(cell == ivec2(2, 2)) * 0.1 + float(ucell != uvec2(0u)) * 0.05;
    FragColor = vec4(c, 1.0);
}
