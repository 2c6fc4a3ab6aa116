#version 300 es
// exercises: ESSL 3.00 arrays: unsized-constructor arrays float[](...) and sized vec3[3](...), .length() on arrays, array assignment and == comparison, arrays as function parameters and as a return type (float[4] f()), const array indexed by a loop index, array of arrays not used
// pending: E0300 GLSL error: Can't resolve type: IncompatibleOperands("Equal(Array ...)") (array == comparison)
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

void main() {
    const float kernel[] = float[](0.25, 0.5, 0.25);
    vec2 offs[3] = vec2[3](vec2(-0.01, 0.0), vec2(0.0), vec2(0.01, 0.0));
    vec3 taps[3];
    for (int i = 0; i < kernel.length(); i++)
        taps[i] = texture(u_tex, v_uv + offs[i]).rgb * kernel[i] * 3.0;
    float w[4] = normalized(float[4](u_weights[0] + 0.1, u_weights[1] + 0.2, u_weights[2] + 0.3, u_weights[3]));
    float copy[4] = w;
    bool same = copy == w;
    vec3 c = weightedTaps(taps, w);
    c *= same ? 1.0 : 0.5;
    c.b += float(offs.length()) * 0.05;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
