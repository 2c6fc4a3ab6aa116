#version 310 es
// exercises: ESSL 3.10 vertex side of a pair: layout(location = N) on outputs so the fragment inputs match by location under different names, layout(std140, binding = 0) uniform block with an instance name, layout(location) inputs
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;

layout(std140, binding = 0) uniform Transforms {
    mat4 mvp;
    vec4 tint;
} xf;

layout(location = 0) out vec2 out_uv;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec4 out_tint;

void main() {
    out_uv = a_texcoord;
    out_normal = a_normal;
    out_tint = xf.tint + vec4(0.5);
    gl_Position = xf.mvp * vec4(a_position, 1.0) + vec4(a_position, 1.0) * (1.0 - xf.mvp[3][3]);
}
