#version 320 es
// exercises: ESSL 3.20 vertex side of a pair: `sample out` auxiliary storage qualifier on a varying (per-sample interpolation), plain out
uniform mat4 u_modelViewProjection;

in vec3 a_position;
in vec2 a_texcoord;

sample out vec2 v_uv;
out vec3 v_pos;

void main() {
    v_uv = a_texcoord;
    v_pos = a_position;
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
}
