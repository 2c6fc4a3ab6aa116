#version 320 es
// exercises: ESSL 3.20 fragment side of a pair: `sample in` varying used for a sharp stripe pattern, textureLod lookup
precision mediump float;

uniform sampler2D u_tex;

sample in vec2 v_uv;
in vec3 v_pos;
out vec4 o_color;

void main() {
    float stripes = smoothstep(0.45, 0.55, fract(v_uv.x * 6.0));
    vec3 c = textureLod(u_tex, v_uv, 0.0).rgb;
    o_color = vec4(mix(c, c.gbr, stripes * 0.5) * (0.8 + 0.2 * v_pos.z), 1.0);
}
