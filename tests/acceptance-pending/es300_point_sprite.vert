#version 300 es
// exercises: ESSL 3.00 vertex side of a point-sprite pair: gl_PointSize written from a distance attenuation, out vec4 colour
// pending: E0900 naga could not write WGSL: Unsupported builtin value: PointSize
uniform mat4 u_modelViewProjection;
uniform float u_pointScale;

in vec3 a_position;
in vec4 a_color;

out vec4 v_color;

void main() {
    gl_Position = u_modelViewProjection * vec4(a_position, 1.0);
    gl_PointSize = (4.0 + 12.0 * u_pointScale) / max(gl_Position.w, 0.1);
    v_color = a_color;
}
