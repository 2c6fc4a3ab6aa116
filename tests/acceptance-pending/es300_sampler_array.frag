#version 300 es
// exercises: ESSL 3.00 an array of samplers (uniform sampler2D u_layers[3]) indexed by constant integral expressions, blended terrain splatting with weights from a control texture
// pending: E0207 arrays of samplers are not supported: declare one sampler per texture unit
precision mediump float;

uniform sampler2D u_layers[3];
uniform sampler2D u_control;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 w = texture(u_control, v_uv).rgb + 0.01;
    w /= w.r + w.g + w.b;
    vec3 c = texture(u_layers[0], v_uv * 4.0).rgb * w.r
           + texture(u_layers[1], v_uv * 4.0).rgb * w.g
           + texture(u_layers[2], v_uv * 4.0).rgb * w.b;
    o_color = vec4(c, 1.0);
}
