#version 300 es
// exercises: ESSL 3.00 fragment side of a point-sprite pair: gl_PointCoord round sprite with a smoothstep edge, sprite texture lookup
// pending: E0900 naga could not write WGSL: Unsupported builtin value: PointCoord
precision mediump float;

uniform sampler2D u_sprite;

in vec4 v_color;
out vec4 o_color;

void main() {
    vec2 pc = gl_PointCoord * 2.0 - 1.0;
    float a = 1.0 - smoothstep(0.8, 1.0, length(pc));
    vec4 tex = texture(u_sprite, gl_PointCoord);
    o_color = vec4(v_color.rgb * tex.rgb, a);
}
