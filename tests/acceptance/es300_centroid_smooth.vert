#version 300 es
// exercises: ESSL 3.00 vertex side of a pair: `invariant gl_Position;`, centroid out vec2, smooth out vec3, invariant out vec4 (a varying the fragment stage reads without invariant, allowed in ESSL 3.00), layout(location) inputs
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;
layout(location = 3) in vec4 a_color;

uniform mat4 u_modelViewProjection;

invariant gl_Position;

centroid out vec2 v_uv;
smooth out vec3 v_normal;
invariant out vec4 v_color;

void main() {
    v_uv = a_texcoord;
    v_normal = a_normal;
    v_color = a_color;
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
}
