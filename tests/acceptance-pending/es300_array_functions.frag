#version 300 es
// exercises: ESSL 3.00 arrays: a global const unsized-constructor array float[](...) and sized vec2[3](...), .length() on arrays and on array parameters, whole-array assignment, arrays as function parameters and as a return type (float[4] f()), const array indexed by a loop index
// pending: E0301 validation failed: Constant [0] kernel is invalid: The type is not constructible (an unsized const array declaration, `const float kernel[] = float[](...)`, whose size comes from the initialiser)
precision mediump float;

uniform sampler2D u_tex;
uniform float u_weights[4];

in vec2 v_uv;
out vec4 o_color;

float[4] normalized(float w[4]) {
    float s = 0.0;
    for (int i = 0; i < w.length(); ++i) s += w[i];
    float r[4];
    for (int i = 0; i < 4; ++i) r[i] = w[i] / max(s, 1e-3);
    return r;
}

vec3 weightedTaps(vec3 taps[3], float w[4]) {
    return taps[0] * w[0] + taps[1] * w[1] + taps[2] * (w[2] + w[3]);
}

const float kernel[] = float[](0.25, 0.5, 0.25);

void main() {
    vec2 offs[3] = vec2[3](vec2(-0.01, 0.0), vec2(0.0), vec2(0.01, 0.0));
    vec3 taps[3];
    for (int i = 0; i < kernel.length(); i++)
        taps[i] = texture(u_tex, v_uv + offs[i]).rgb * kernel[i] * 3.0;
    float w[4] = normalized(float[4](u_weights[0] + 0.1, u_weights[1] + 0.2, u_weights[2] + 0.3, u_weights[3]));
    float copy[4];
    copy = w;
    copy[3] *= 0.5;
    vec3 c = weightedTaps(taps, copy);
    c.b += float(offs.length()) * 0.05 + w[3] * 0.1;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
