#version 300 es
// exercises: ESSL 3.00 gl_VertexID used arithmetically without indexing an array: per-vertex barycentric-style colour from (gl_VertexID % 3), int-to-float conversion, plain position transform
uniform mat4 u_modelViewProjection;

in vec3 a_position;
in vec2 a_texcoord;

out vec3 v_bary;
out vec2 v_uv;

void main() {
    int k = gl_VertexID % 3;
    v_bary = vec3(float(k == 0), float(k == 1), float(k == 2)) * 0.5 + 0.25;
    v_uv = a_texcoord;
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
}
