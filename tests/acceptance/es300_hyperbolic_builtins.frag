#version 300 es
// exercises: ESSL 3.00 hyperbolic built-ins with scalar and vector overloads: sinh, cosh, tanh, asinh, acosh (argument >= 1), atanh (argument in (-1, 1)); tanh soft clipping of an HDR texture, out vec4
precision highp float;

uniform sampler2D u_hdr;
uniform float u_drive;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 p = v_uv * 2.0 - 1.0;
    vec3 hdr = texture(u_hdr, v_uv).rgb * (1.0 + 3.0 * u_drive);
    vec3 soft = tanh(hdr);
    float s = sinh(p.x) / sinh(1.0);
    float c = cosh(p.y) - 1.0;             // 0..0.54
    vec2 as = asinh(p * 2.0) / asinh(2.0);
    float ac = acosh(1.0 + v_uv.x * 2.0) / acosh(3.0);
    float at = atanh(p.y * 0.9) / atanh(0.9);
    vec3 col = soft * 0.7;
    col += 0.15 * vec3(s * 0.5 + 0.5, c, ac);
    col += 0.1 * vec3(as * 0.5 + 0.5, at * 0.5 + 0.5);
    o_color = vec4(clamp(col, 0.0, 1.0), 1.0);
}
