#version 300 es
// exercises: ESSL 3.00 switch statements without fall-through: int selector from a varying-derived cell index, several labels on one body, default placed in the middle, a nested switch on a uniform int in a helper, braced case blocks with break, return from inside a case, uint switch with u-suffixed labels
// pending: E0218 a `switch` case of the frag stage falls through to the next (every case of modeTint ends with `return`, none falls through)
precision mediump float;
precision highp int;

uniform int u_mode;
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

vec3 modeTint(int mode) {
    switch (mode) {
        case 1: return vec3(1.0, 0.9, 0.8);
        case 2: return vec3(0.8, 1.0, 0.9);
        default: return vec3(0.9, 0.9, 1.0);
    }
}

void main() {
    int cell = int(v_uv.x * 4.0) + 4 * int(v_uv.y * 4.0);   // 0..15
    vec3 c = vec3(0.1);
    switch (cell % 6) {
        case 0:
            c.rg += vec2(0.3);
            break;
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
            break;
    }
    uint q = uint(cell) / 4u;
    switch (q) {
        case 0u: c *= 1.0; break;
        case 1u: c *= 0.9; break;
        case 2u: c *= 0.8; break;
        default: c *= 0.7; break;
    }
    vec3 tex = texture(u_tex, v_uv).rgb;
    o_color = vec4(clamp(c + tex * 0.5 * modeTint(u_mode), 0.0, 1.0), 1.0);
}
