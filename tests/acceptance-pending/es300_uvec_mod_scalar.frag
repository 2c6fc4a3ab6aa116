#version 300 es
// exercises: ESSL 3.00 integer vector-scalar operators: uvec2 % uint, ivec3 % int, uvec2 / uint and ivec2 * int, for an atlas tile index and a checker
// pending: E0301 validation failed: Operation Modulo can't work with a uvec2 and a uint (vector % scalar on integers)
precision mediump float;
precision highp int;

uniform sampler2D u_atlas;
uniform int u_tiles;

in vec2 v_uv;
out vec4 o_color;

void main() {
    uvec2 cell = uvec2(v_uv * 8.0);
    uvec2 tile = cell % 4u;
    ivec3 wrap = ivec3(cell, u_tiles) % 3;
    uvec2 halfCell = cell / 2u;
    ivec2 scaled = ivec2(cell) * 2;
    vec2 uv = (vec2(tile) + fract(v_uv * 8.0)) / 4.0;
    vec3 c = textureLod(u_atlas, uv, 0.0).rgb * (0.7 + 0.1 * vec3(wrap));
    c += 0.02 * vec3(vec2(halfCell), float(scaled.x + scaled.y) * 0.1);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
