#version 300 es
// exercises: ESSL 3.00 constant expressions: const built-in calls in initialisers (sqrt, radians, normalize, length, max, pow), array sizes from const int arithmetic, const uint shifts, const mat2 and const struct used at run time, a Gaussian kernel sized by a const int
precision highp float;

const int TAPS = 2 * 3 + 1;                 // 7
const int HALF = TAPS / 2;
const float SIGMA = sqrt(4.0);              // 2
const float PI = radians(180.0);
const vec3 LIGHT = normalize(vec3(1.0, 2.0, 2.0));
const float NORM = 1.0 / (sqrt(2.0 * PI) * SIGMA);
const mat2 ROT = mat2(0.8, 0.6, -0.6, 0.8);
const uint MASK = (1u << 3) - 1u;           // 7
const float LEN = length(vec2(3.0, 4.0));   // 5
const float MX = max(pow(2.0, 3.0), 7.0);   // 8

struct Cfg { float gain; vec2 dir; };
const Cfg CFG = Cfg(0.9, vec2(1.0, 0.0));

uniform sampler2D u_image;

in vec2 v_uv;
out vec4 o_color;

void main() {
    float w[TAPS];
    float sum = 0.0;
    for (int i = 0; i < TAPS; i++) {
        float x = float(i - HALF);
        w[i] = NORM * exp(-x * x / (2.0 * SIGMA * SIGMA));
        sum += w[i];
    }
    vec3 c = vec3(0.0);
    vec2 dir = ROT * CFG.dir * 0.01;
    for (int i = 0; i < TAPS; i++)
        c += texture(u_image, v_uv + dir * float(i - HALF)).rgb * (w[i] / sum);
    c *= CFG.gain * (LEN / 5.0) * (MX / 8.0);
    c.b = mix(c.b, dot(LIGHT, vec3(v_uv, 0.5)), 0.3);
    c.g += float(MASK) * 0.01;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
