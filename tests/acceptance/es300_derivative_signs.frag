#version 300 es
// exercises: ESSL 3.00 derivative signs and screen orientation: dFdx/dFdy of gl_FragCoord.xy (+1 each in OpenGL's lower-left window space), signed dFdx/dFdy of the uv varying shown as colour, dFdy of a screen-space ramp, no fwidth (which hides the sign)
precision highp float;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 fx = dFdx(gl_FragCoord.xy);         // (1, 0)
    vec2 fy = dFdy(gl_FragCoord.xy);         // (0, 1)
    vec2 du = dFdx(v_uv) * 24.0;
    vec2 dv = dFdy(v_uv) * 24.0;
    float ramp = dFdy(gl_FragCoord.y * 0.01 + v_uv.x) * 10.0;
    vec3 c;
    c.r = 0.5 + 0.25 * fx.x + 0.2 * du.x + 0.1 * du.y;
    c.g = 0.5 + 0.25 * fy.y + 0.2 * dv.y + 0.1 * dv.x;
    c.b = 0.5 + 0.2 * ramp - 0.1 * (fx.y + fy.x);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
