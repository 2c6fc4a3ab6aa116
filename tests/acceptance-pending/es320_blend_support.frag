#version 320 es
// exercises: ESSL 3.20 advanced blend equations: layout(blend_support_multiply, blend_support_screen) out; declaration alongside a single out vec4
// pending: E0300 GLSL error: Unexpected qualifier (layout(blend_support_multiply, ...) out;)
precision mediump float;

layout(blend_support_multiply, blend_support_screen) out;

uniform sampler2D u_layer;

in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() {
    o_color = texture(u_layer, v_uv);
}
