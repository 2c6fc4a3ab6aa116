#version 300 es
// exercises: ESSL 3.00 switch on a uniform int choosing a tone-mapping operator (Reinhard, ACES fit, Uncharted 2) after a texture() read, a helper function per operator, uniform control flow
precision highp float;

uniform sampler2D u_hdr;
uniform int u_operator;
uniform float u_exposure;

in vec2 v_uv;
out vec4 o_color;

vec3 uncharted2(vec3 x) {
    const float A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
    return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
}

vec3 acesFit(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

void main() {
    vec3 hdr = texture(u_hdr, v_uv).rgb * u_exposure;
    vec3 c;
    switch (u_operator) {
    case 0:
        c = hdr / (hdr + vec3(1.0));
        break;
    case 1:
        c = acesFit(hdr);
        break;
    case 2:
        c = uncharted2(hdr * 2.0) / uncharted2(vec3(11.2));
        break;
    default:
        c = clamp(hdr, 0.0, 1.0);
    }
    o_color = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
}
