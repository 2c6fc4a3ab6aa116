#version 310 es
// exercises: ESSL 3.10 vertex side of a pair: layout(std140, binding = 0) uniform block with an instance name, layout(location = N) on both the inputs and the outputs (the fragment inputs use the same names and locations), a zero-safe block matrix
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;

layout(std140, binding = 0) uniform Transforms {
    mat4 mvp;
    vec4 tint;
} xf;

layout(location = 0) out vec2 v_uv;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec4 v_tint;

void main() {
    v_uv = a_texcoord;
    v_normal = a_normal;
    v_tint = xf.tint + vec4(0.5);
    gl_Position = xf.mvp * vec4(a_position, 1.0) + vec4(a_position, 1.0) * (1.0 - xf.mvp[3][3]);
}
