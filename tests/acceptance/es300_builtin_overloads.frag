#version 300 es
// exercises: ESSL 3.00 remaining built-in overloads: faceforward taking its negating branch, step(vec, vec), clamp(ivec, int, int), clamp(uvec, uint, uint), min(uvec, uint), max(ivec, int), lessThan/greaterThanEqual on uvec, equal/notEqual on bvec, abs/sign on ivec3, mix(float, float, float), distance on vec2, dot on vec4
precision highp float;
precision highp int;

uniform sampler2D u_tex;

in vec2 v_uv;
in vec3 v_normal;
out vec4 o_color;

void main() {
    vec3 n = vec3(0.0, 0.0, 1.0);
    vec3 i = normalize(vec3(v_uv - 0.5, 1.0));         // along +z: dot(n, i) > 0
    vec3 ff = faceforward(n, i, n);                    // -n
    vec2 st = step(vec2(0.3, 0.6), v_uv);
    ivec2 cell = ivec2(v_uv * 10.0) - 5;
    ivec2 ci = clamp(cell, -3, 3);
    uvec2 uc = clamp(uvec2(v_uv * 10.0), 2u, 7u);
    uvec2 um = min(uvec2(v_uv * 10.0), 5u);
    ivec2 im = max(cell, -2);
    bvec2 lt = lessThan(um, uvec2(3u));
    bvec2 ge = greaterThanEqual(uc, uvec2(4u, 6u));
    bvec2 eq = equal(lt, ge);
    bvec2 ne = notEqual(lt, bvec2(true, false));
    ivec3 a3 = abs(ivec3(cell, -7));
    ivec3 s3 = sign(ivec3(cell, 0));
    float m = mix(0.2, 0.8, v_uv.y);
    float d = distance(v_uv, vec2(0.5));
    float d4 = dot(vec4(v_uv, 0.5, 1.0), vec4(0.25));
    vec3 tex = texture(u_tex, v_uv).rgb;
    vec3 c = tex * 0.4 + 0.15 * (ff * -0.5 + 0.5);
    c += 0.1 * vec3(st, m) + 0.02 * vec3(vec2(ci + 3), float(uc.x + uc.y) * 0.2);
    c += 0.02 * vec3(vec2(um), float(im.x + im.y + 4)) + 0.05 * vec3(vec2(eq), float(ne.x) + float(ne.y));
    c += 0.01 * vec3(a3) + 0.03 * vec3(s3 + 1) + vec3(d * 0.2, d4 * 0.2, 0.0);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
