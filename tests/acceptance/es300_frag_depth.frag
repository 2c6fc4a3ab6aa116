#version 300 es
// exercises: ESSL 3.00 gl_FragDepth written from a sphere-impostor depth (core in 3.00), out vec4 colour
precision highp float;

uniform vec3 u_color;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 p = v_uv * 2.0 - 1.0;
    float z = sqrt(max(1.0 - dot(p, p), 0.0));
    gl_FragDepth = 0.5 - 0.25 * z;
    o_color = vec4(u_color * (0.3 + 0.7 * z), 1.0);
}
