#version 300 es
// exercises: ESSL 3.00 modf with scalar and vector out parameters: integer and fractional parts of a scrolling uv drive a tile index and an in-tile gradient
// pending: E0300 GLSL error: Unknown function 'modf'
precision highp float;

uniform sampler2D u_tiles;
uniform float u_scroll;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 whole;
    vec2 f = modf(v_uv * 4.0 + u_scroll, whole);
    float wi;
    float fx = modf(v_uv.x * 7.3, wi);
    vec3 c = texture(u_tiles, (whole + 0.5) / 5.0).rgb;
    c *= 0.5 + 0.5 * vec3(f, fx);
    c += 0.05 * wi;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
