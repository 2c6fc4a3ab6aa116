#version 300 es
// exercises: ESSL 3.00 vertex side of a pair: `invariant gl_Position;`, flat out int / flat out uvec2 / flat out vec3 varyings, centroid out vec2, smooth out vec3, invariant out vec4, layout(location) vertex inputs, gl_InstanceID
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;
layout(location = 3) in vec4 a_color;

uniform mat4 u_modelViewProjection;

invariant gl_Position;

flat out int v_face;
flat out uvec2 v_cell;
flat out vec3 v_flatNormal;
centroid out vec2 v_uv;
smooth out vec3 v_smoothColor;
invariant out vec4 v_position;

void main() {
    v_face = int(a_position.x > 0.0) + 2 * int(a_position.y > 0.0) + gl_InstanceID;
    v_cell = uvec2(a_texcoord * 4.0 + 0.5);
    v_flatNormal = a_normal * 0.5 + 0.5;
    v_uv = a_texcoord;
    v_smoothColor = a_color.rgb;
    v_position = u_modelViewProjection * vec4(a_position, 1.0);
    gl_Position = v_position;
}
