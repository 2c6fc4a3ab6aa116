#version 310 es
// exercises: ESSL 3.10 vertex side of a pair: layout(std140) uniform block with an instance name shared with the fragment stage (same name and members, no binding), layout(location) vertex inputs, loose mat4 uniform beside the block
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;

layout(std140) uniform Material {
    vec4 tint;
    vec4 specular;
    float gloss;
} mat;

uniform mat4 u_modelViewProjection;

out vec2 v_uv;
out vec3 v_normal;
out vec4 v_tint;

void main() {
    v_uv = a_texcoord;
    v_normal = a_normal;
    v_tint = mat.tint + vec4(0.5);
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
}
