#version 300 es
// exercises: ESSL 3.00 vertex side of a pair: flat out int and flat out uint varyings that are the same on every vertex of a draw (from gl_InstanceID and a uniform int, so the provoking-vertex convention does not matter), flat out uvec2, smooth out vec2
uniform mat4 u_modelViewProjection;
uniform int u_materialId;

in vec3 a_position;
in vec2 a_texcoord;

flat out int v_material;
flat out uint v_instance;
flat out uvec2 v_tile;
out vec2 v_uv;

void main() {
    v_material = u_materialId + gl_InstanceID * 4;
    v_instance = uint(gl_InstanceID);
    v_tile = uvec2(u_materialId, u_materialId + 1) % uvec2(4u);
    v_uv = a_texcoord;
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
}
