#version 300 es
// exercises: ESSL 3.00 compile-time evaluation of built-ins and operators in const initialisers, compared with the exact values the spec gives: mod(-1, 3) = 2 (floor-based), fract(-0.25) = 0.75, floor/ceil/trunc/roundEven of negatives and ties, sign(0), step at the edge, clamp, int(-1.7) = -1, -8 >> 1 = -4 (arithmetic), -1 & 255 = 255, uint wrap-around, atan(1, -1) = 3pi/4, pow/exp2/log2/inversesqrt of exact values, min/max on ivec
// pending: E0300 GLSL error: Not implemented as constant expression: SmoothStep built-in function
precision highp float;
precision highp int;

const float kMod = mod(-1.0, 3.0);            // 2
const float kFract = fract(-0.25);            // 0.75
const vec2 kFloorCeil = vec2(floor(-0.5), ceil(-1.5));   // (-1, -1)
const float kTrunc = trunc(-2.7);             // -2
const float kRoundEven = roundEven(2.5) + roundEven(-3.5);   // 2 + -4 = -2
const vec3 kSign = sign(vec3(-2.0, 0.0, 3.0));           // (-1, 0, 1)
const float kStep = step(0.5, 0.5);           // 1
const float kClamp = clamp(1.7, 0.0, 1.0);    // 1
const int kInt = int(-1.7);                   // -1
const int kShift = -8 >> 1;                   // -4
const int kAnd = -1 & 255;                    // 255
const uint kWrap = (4294967295u + 2u);        // 1
const float kAtan = atan(1.0, -1.0);          // 2.35619449
const float kPow = pow(4.0, 0.5) + exp2(3.0) + log2(8.0) + inversesqrt(16.0);  // 2 + 8 + 3 + 0.25
const ivec2 kMinMax = max(ivec2(-3, 5), ivec2(2, -7)) + min(ivec2(-3, 5), ivec2(2, -7));  // (2,5)+(-3,-7)
const float kSmooth = smoothstep(0.0, 2.0, 1.0);   // 0.5
const float kMix = mix(2.0, 6.0, 0.25);       // 3

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

float ok(float v, float expected) { return 1.0 - smoothstep(0.0, 1e-3, abs(v - expected)); }

void main() {
    float score = 0.0;
    score += ok(kMod, 2.0);
    score += ok(kFract, 0.75);
    score += ok(kFloorCeil.x + kFloorCeil.y, -2.0);
    score += ok(kTrunc, -2.0);
    score += ok(kRoundEven, -2.0);
    score += ok(dot(kSign, vec3(1.0, 10.0, 100.0)), 99.0);
    score += ok(kStep + kClamp, 2.0);
    score += ok(float(kInt), -1.0);
    score += ok(float(kShift), -4.0);
    score += ok(float(kAnd), 255.0);
    score += ok(float(kWrap), 1.0);
    score += ok(kAtan, 2.3561945);
    score += ok(kPow, 13.25);
    score += ok(float(kMinMax.x * 10 + kMinMax.y), -12.0);
    score += ok(kSmooth + kMix, 3.5);
    vec3 tex = texture(u_tex, v_uv).rgb;
    // each failing check darkens one band of the picture
    o_color = vec4(tex * (score / 15.0), 1.0);
    o_color.g = mix(o_color.g, score / 15.0, 0.5);
}
