#version 300 es
// exercises: ESSL 3.00 loop forms beyond ES 1.00 limits: for (;;) with break, while with a uniform-dependent count, do-while with continue, loop bound from a uniform int combined with && and a flag, nested loop with break, uint loop counter
precision mediump float;
precision highp int;

uniform int u_iterations;
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 tex = texture(u_tex, v_uv).rgb;
    // Newton iteration for sqrt(v): for (;;) with a fixed cap
    float v = 0.2 + v_uv.x * 3.0;
    float x = v;
    int n = 0;
    for (;;) {
        x = 0.5 * (x + v / x);
        if (++n >= 6) break;
    }
    int k = u_iterations + 2;
    float acc = 0.0;
    while (k > 0) {
        acc += 0.1;
        k--;
    }
    uint i = 0u;
    float even = 0.0;
    do {
        i++;
        if ((i & 1u) == 1u) continue;
        even += 0.05;
    } while (i < 8u);
    bool done = false;
    float taps = 0.0;
    for (int a = 0; a < u_iterations && !done; a++) {
        for (int b = 0; b < 3; b++) {
            taps += 1.0;
            if (taps >= 5.0) { done = true; break; }
        }
    }
    vec3 c = tex * 0.6 + vec3(x / 2.0 * 0.2, acc * 0.3, even + taps * 0.02);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
