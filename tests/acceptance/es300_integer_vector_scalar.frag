#version 300 es
// exercises: ESSL 3.00 integer vector-with-scalar operators (other than %): ivec2 << int and >> int, uvec2 & uint, | and ^ with a scalar, ivec3 / int, ivec2 * int, int - ivec2, uvec3 + uint, shift of an int by an ivec-free scalar uint
precision mediump float;
precision highp int;

uniform sampler2D u_tex;
uniform int u_shift;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 cell = ivec2(v_uv * 16.0);
    ivec2 up = cell << 1;
    ivec2 down = cell >> u_shift;
    uvec2 u = uvec2(cell);
    uvec2 masked = u & 7u;
    uvec2 ored = u | 16u;
    uvec2 xored = u ^ 5u;
    ivec3 third = ivec3(cell, 15) / 3;
    ivec2 twice = cell * 2;
    ivec2 flipped = 15 - cell;
    uvec3 plus = uvec3(u, 1u) + 2u;
    int sh = 1 << uint(u_shift);
    vec3 c = texture(u_tex, v_uv).rgb * 0.5;
    c += 0.02 * vec3(vec2(up) / 2.0, float(sh));
    c += 0.03 * vec3(vec2(down), float(masked.x + masked.y));
    c += 0.01 * vec3(vec2(ored - 16u), float(xored.x)) + 0.005 * vec3(third) + 0.004 * vec3(vec2(twice), float(plus.z));
    c.b += 0.01 * float(flipped.x + flipped.y);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
