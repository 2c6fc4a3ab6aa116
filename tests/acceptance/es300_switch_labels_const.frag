#version 300 es
// exercises: ESSL 3.00 switch corner cases: negative case labels (case -1), labels from const int expressions (case BASE * 2, case BASE + 1), a switch with only a default, a selector expression with a side effect evaluated once, a switch on an int from a uint conversion, break-terminated cases only
precision mediump float;
precision highp int;

const int BASE = 2;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

int g_evaluations = 0;

int selector(int v) { g_evaluations++; return v; }

void main() {
    int k = int(v_uv.x * 6.0) - 2;              // -2..3
    vec3 c = vec3(0.1);
    switch (selector(k)) {
        case -2: c.r += 0.2; break;
        case -1: c.r += 0.4; break;
        case BASE + 1: c.g += 0.4; break;       // 3
        case BASE * 1 - 2: c.b += 0.4; break;   // 0
        default: c += vec3(0.15); break;
    }
    switch (k) {
        default:
            c *= 1.1;
            break;
    }
    uint u = uint(k + 2);
    switch (int(u % 3u)) {
        case 0: c.g += 0.1; break;
        case 1: c.b += 0.1; break;
        case 2: c.r += 0.1; break;
    }
    vec3 tex = texture(u_tex, v_uv).rgb;
    o_color = vec4(clamp(c + tex * 0.4 + 0.1 * float(g_evaluations), 0.0, 1.0), 1.0);
}
