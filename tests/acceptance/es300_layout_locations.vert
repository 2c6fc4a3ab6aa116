#version 300 es
// exercises: ESSL 3.00 layout(location = N) on every vertex input in non-sequential order, multiple inputs, out varyings to the paired fragment shader, uniform mat4 model/view/projection, world-space normal
layout(location = 3) in vec4 a_color;
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_texcoord;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;

out vec4 v_color;
out vec3 v_normal;
out vec2 v_uv;

void main() {
    v_color = a_color;
    v_normal = mat3(u_model) * a_normal;
    v_uv = a_texcoord;
    gl_Position = u_projection * u_view * u_model * vec4(a_position, 1.0);
}
