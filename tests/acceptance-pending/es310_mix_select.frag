#version 310 es
// exercises: ESSL 3.10 mix() with a bvec selector for int, uint and bool vectors (mix(ivec, ivec, bvec), mix(uvec, uvec, bvec), mix(bvec, bvec, bvec)) and for float vectors, scalar mix(int, int, bool)
// pending: E0300 GLSL error: Ambiguous best function for 'mix' (mix(ivec, ivec, bvec) and the uint/bool forms)
precision highp float;
precision highp int;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 cell = ivec2(v_uv * 8.0);
    bvec2 odd = equal(cell & 1, ivec2(1));
    ivec2 a = mix(cell, ivec2(7) - cell, odd);
    uvec2 u = mix(uvec2(cell), uvec2(3u), not(odd));
    bvec2 sel = mix(odd, bvec2(true, false), bvec2(v_uv.x > 0.5, v_uv.y > 0.5));
    int s = mix(1, 5, odd.x);
    vec3 tex = texture(u_tex, v_uv).rgb;
    vec3 f = mix(tex, tex.bgr, bvec3(sel, odd.y));
    vec3 c = f * 0.6 + 0.05 * vec3(vec2(a), float(s)) + 0.05 * vec3(vec2(u), 0.0);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
