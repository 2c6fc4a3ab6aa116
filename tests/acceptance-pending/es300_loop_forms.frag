#version 300 es
// exercises: ESSL 3.00 loop forms beyond ES 1.00 limits: for (;;) with break, while with a declaration in the condition (while (bool go = ...)), do-while with continue, loop bound from a uniform int, nested loop with a labelled-free early exit flag, int and uint counters
// pending: E0300 GLSL error: Expected LeftParen, found Identifier("go") (a declaration as the condition of while)
precision mediump float;
precision highp int;

uniform int u_iterations;
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    // Newton iteration for sqrt(v): for (;;) with a fixed cap
    float v = 0.2 + v_uv.x * 3.0;
    float x = v;
    int n = 0;
    for (;;) {
        x = 0.5 * (x + v / x);
        if (++n >= 6) break;
    }
    // count down with a declaration in the while condition
    int k = u_iterations + 2;
    float acc = 0.0;
    while (bool go = k > 0) {
        acc += 0.1;
        k--;
    }
    // do-while with continue on odd steps
    uint i = 0u;
    float even = 0.0;
    do {
        i++;
        if ((i & 1u) == 1u) continue;
        even += 0.05;
    } while (i < 8u);
    // uniform-bounded nested loop with an exit flag
    bool done = false;
    float taps = 0.0;
    for (int a = 0; a < u_iterations && !done; a++) {
        for (int b = 0; b < 3; b++) {
            taps += 1.0;
            if (taps >= 5.0) { done = true; break; }
        }
    }
    vec3 c = texture(u_tex, v_uv).rgb * 0.6;
    c += vec3(x / 2.0 * 0.2, acc * 0.3, even + taps * 0.02);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
