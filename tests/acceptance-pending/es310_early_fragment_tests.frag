#version 310 es
// exercises: ESSL 3.10 layout(early_fragment_tests) in; fragment shader with a plain texture and lighting output
// pending: E0301 validation failed: Capability Capabilities(EARLY_DEPTH_TEST) is not supported
precision mediump float;

layout(early_fragment_tests) in;

uniform sampler2D u_tex;
uniform vec3 u_lightDir;

in vec2 v_uv;
in vec3 v_normal;
out vec4 o_color;

void main() {
    float ndl = max(dot(normalize(v_normal + vec3(0.0, 0.0, 1e-3)), normalize(u_lightDir + vec3(0.2, 0.3, 0.8))), 0.0);
    o_color = vec4(texture(u_tex, v_uv).rgb * (0.25 + 0.75 * ndl), 1.0);
}
