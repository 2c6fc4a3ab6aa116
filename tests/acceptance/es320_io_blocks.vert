#version 320 es
// exercises: ESSL 3.20 vertex side of a pair: output interface block with an instance name (out VertexData { ... } vs_out) holding smooth vec3/vec2 and a flat int member that is the same on every vertex (from gl_InstanceID and a uniform), core in 3.20 without GL_EXT_shader_io_blocks
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;

uniform mat4 u_modelViewProjection;
uniform int u_variant;

out VertexData {
    vec3 normal;
    vec2 uv;
    flat int quadrant;
} vs_out;

void main() {
    vs_out.normal = a_normal;
    vs_out.uv = a_texcoord;
    vs_out.quadrant = (u_variant + gl_InstanceID) % 4;
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
}
