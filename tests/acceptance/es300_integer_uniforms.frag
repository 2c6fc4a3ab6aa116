#version 300 es
// exercises: ESSL 3.00 loose uniforms of integer and boolean vector types: ivec2, ivec3, uvec2, uvec4, bvec2, bvec3 (std140 packing of bools as 32-bit words), uint and bool scalars, used in arithmetic, indexing and selects
precision mediump float;
precision highp int;

uniform ivec2 u_grid;
uniform ivec3 u_offsets;
uniform uvec2 u_mask;
uniform uvec4 u_channels;
uniform bvec2 u_flip;
uniform bvec3 u_enable;
uniform uint u_seed;
uniform bool u_invert;
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 grid = max(u_grid, ivec2(1));
    vec2 uv = vec2(u_flip.x ? 1.0 - v_uv.x : v_uv.x, u_flip.y ? 1.0 - v_uv.y : v_uv.y);
    ivec2 cell = ivec2(uv * vec2(grid * 4));
    int sum = cell.x + cell.y + u_offsets.x + u_offsets.y * 2 + u_offsets.z * 3;
    uint bits = (uint(sum) & (u_mask.x | 3u)) ^ (u_mask.y & 1u);
    vec3 tex = texture(u_tex, uv).rgb;
    vec3 enable = vec3(u_enable) * 0.5 + 0.5;
    vec3 c = tex * enable;
    c += 0.05 * vec3(float(bits & 7u), float(u_channels.x + u_channels.y) * 0.5, float(u_channels.z + u_channels.w + u_seed) * 0.25);
    c = u_invert ? mix(c, 1.0 - c, 0.3) : c;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
