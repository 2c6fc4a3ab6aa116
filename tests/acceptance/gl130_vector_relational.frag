// exercises: GLSL 1.30 vector relational built-ins lessThan, lessThanEqual, greaterThan, greaterThanEqual, equal, notEqual on vec/ivec/uvec, any, all, not on bvec, mix(vec, vec, bvec) selection, bvec to vec conversion
#version 130

uniform vec4 threshold;

in vec4 value;
in vec2 uv;
out vec4 fragColor;

void main()
{
    bvec4 lt = lessThan(value, threshold);
    bvec4 ge = greaterThanEqual(value, threshold);
    bvec3 le = lessThanEqual(value.xyz, vec3(0.5));
    bvec2 gt = greaterThan(uv, vec2(0.5));
    ivec2 cell = ivec2(uv * 4.0);
    bvec2 eq = equal(cell, ivec2(1, 2));
    bvec2 ne = notEqual(uvec2(cell), uvec2(3u));

    vec3 a = vec3(0.9, 0.3, 0.1);
    vec3 b = vec3(0.1, 0.4, 0.8);
    vec3 col = mix(a, b, le);                      // per-component select
    col *= 0.6 + 0.4 * vec3(lt.xyz);
    if (any(eq))
        col += 0.15;
    if (all(ne))
        col *= 0.85;
    if (all(not(gt)))
        col.g += 0.1;
    col.b += 0.1 * float(ge.w);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
