// exercises: GLSL 1.30 vector relational built-ins on vec, ivec and uvec operands: lessThan, lessThanEqual, greaterThan, greaterThanEqual, equal and notEqual (also on bvec), any, all and not on bvec2/bvec3/bvec4, a bvec converted to vec for colour, == on whole vectors against equal()
#version 130

uniform vec4 limits;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec4 v = vec4(uv, 1.0 - uv);
    bvec4 lt = lessThan(v, limits);
    bvec4 le = lessThanEqual(v, vec4(0.5));
    bvec3 gt = greaterThan(vec3(uv, uv.x * uv.y), vec3(0.3, 0.6, 0.2));
    bvec2 ge = greaterThanEqual(uv, uv.yx);
    ivec3 iv = ivec3(uv * 8.0, 4);
    bvec3 ieq = equal(iv, ivec3(3, 4, 4));
    bvec3 ine = notEqual(iv, ivec3(2));
    uvec2 u = uvec2(uv * 6.0);
    bvec2 ult = lessThan(u, uvec2(3u));
    bvec2 ugt = greaterThan(u, uvec2(1u, 4u));
    bvec2 beq = equal(ult, ugt);
    bvec4 bne = notEqual(lt, le);
    bool wholeEq = iv == ivec3(iv.x, iv.y, 4);          // always true
    bool sameAsAll = all(equal(iv, ivec3(iv.xy, 4)));

    vec3 col = vec3(0.05);
    col += 0.15 * vec3(lt.xyz) + 0.1 * vec3(not(le.xyz));
    col.r += any(gt) ? 0.1 : 0.0;
    col.g += all(gt.xy) ? 0.2 : 0.0;
    col.b += 0.1 * float(ge.x) + 0.1 * float(any(ieq)) + 0.05 * float(all(ine));
    col.r += 0.1 * float(all(ult)) + 0.05 * float(any(ugt));
    col.g += 0.05 * vec2(beq).x + 0.05 * float(any(bne));
    if (!(wholeEq && sameAsAll))
        col = vec3(1.0, 0.0, 1.0);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
