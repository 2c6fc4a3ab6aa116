#version 300 es
// exercises: ESSL 3.00 alpha test with discard on a texture read, then more sampling (discard demotes to a helper invocation: still uniform, no W0030), texture() with a bias
precision mediump float;
in vec2 v_uv;
out vec4 o_color;
uniform sampler2D u_albedo;
uniform sampler2D u_detail;
void main() {
    vec4 a = texture(u_albedo, v_uv);
    if (a.a < 0.5) {
        discard;
    }
    vec4 d = texture(u_detail, v_uv * 8.0, -0.5);
    o_color = vec4(a.rgb * d.rgb, 1.0);
}
