#version 300 es
// exercises: ESSL 3.00 fragment side of a pair: flat in int / uint / uvec2, a material palette in a const vec3[4] indexed by the flat int, atlas tile offset from the flat uvec2, integer ops on flat inputs
precision mediump float;
precision highp int;

uniform sampler2D u_atlas;

flat in int v_material;
flat in uint v_instance;
flat in uvec2 v_tile;
in vec2 v_uv;

out vec4 o_color;

const vec3 kPalette[4] = vec3[4](vec3(1.0, 0.6, 0.5), vec3(0.6, 1.0, 0.5), vec3(0.5, 0.6, 1.0), vec3(1.0, 1.0, 0.6));

void main() {
    vec3 tint = kPalette[v_material & 3];
    vec2 tileUv = (vec2(v_tile) + v_uv) * 0.5;
    vec3 tex = texture(u_atlas, tileUv).rgb;
    float inst = float(v_instance + 1u) * 0.5;
    o_color = vec4(tex * tint * inst, 1.0);
}
