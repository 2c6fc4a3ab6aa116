#version 300 es
// exercises: ESSL 3.00 switch statements: int selector from a varying-derived cell index, fall-through between case labels, several labels on one body, default in the middle, nested switch on a uniform int, break inside braced case blocks, uint switch with u-suffixed labels
// pending: E0218 a `switch` case of the frag stage falls through to the next
precision mediump float;
precision highp int;

uniform int u_mode;
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

vec3 modeTint(int mode) {
    vec3 t;
    switch (mode) {
        case 1: t = vec3(1.0, 0.9, 0.8); break;
        case 2: t = vec3(0.8, 1.0, 0.9); break;
        default: t = vec3(0.9, 0.9, 1.0); break;
    }
    return t;
}

void main() {
    int cell = int(v_uv.x * 4.0) + 4 * int(v_uv.y * 4.0);   // 0..15
    vec3 c = vec3(0.1);
    switch (cell % 6) {
        case 0:
            c.r += 0.3;          // falls through into case 1
        case 1:
            c.g += 0.3;
            break;
        case 2:
        case 3: {
            c.b += 0.5;
            break;
        }
        default:
            c += vec3(0.2);
            break;
        case 5:
            c.rg += vec2(0.4, 0.1);
    }
    uint q = uint(cell) / 4u;
    switch (q) {
        case 0u: c *= 1.0; break;
        case 1u: c *= 0.9; break;
        case 2u: c *= 0.8; break;
        default: c *= 0.7;
    }
    vec3 tex = texture(u_tex, v_uv).rgb;
    o_color = vec4(clamp(c + tex * 0.5 * modeTint(u_mode), 0.0, 1.0), 1.0);
}
