#version 300 es
// exercises: ESSL 3.00 HDR tone-mapping operators side by side in screen thirds: Reinhard, Uncharted-2 filmic (Hable) with a white point, ACES fitted with mat3 input/output transforms (column-major constructors), exposure uniform, linear-to-sRGB with mix over a lessThanEqual bvec3
precision highp float;

uniform sampler2D u_hdr;
uniform float u_exposure;

in vec2 v_uv;
out vec4 o_color;

const mat3 ACESInput = mat3(0.59719, 0.07600, 0.02840,
                            0.35458, 0.90834, 0.13383,
                            0.04823, 0.01566, 0.83777);
const mat3 ACESOutput = mat3(1.60475, -0.10208, -0.00327,
                             -0.53108, 1.10813, -0.07276,
                             -0.07367, -0.00605, 1.07602);

vec3 RRTAndODTFit(vec3 v) {
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return a / b;
}

vec3 hable(vec3 x) {
    const float A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
    return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
}

vec3 toSRGB(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, c * 12.92, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    vec3 hdr = texture(u_hdr, v_uv).rgb * (1.0 + 4.0 * u_exposure) * (0.5 + v_uv.y);
    vec3 reinhard = hdr / (1.0 + hdr);
    vec3 filmic = hable(hdr * 2.0) / hable(vec3(11.2));
    vec3 aces = clamp(ACESOutput * RRTAndODTFit(ACESInput * hdr), 0.0, 1.0);
    float w1 = smoothstep(0.31, 0.35, v_uv.x), w2 = smoothstep(0.64, 0.68, v_uv.x);
    vec3 c = mix(mix(reinhard, filmic, w1), aces, w2);
    o_color = vec4(toSRGB(c), 1.0);
}
