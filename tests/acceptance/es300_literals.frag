#version 300 es
// exercises: ESSL 3.00 literals of every form: decimal, octal (017) and hexadecimal (0x1F, 0XaB) ints, u/U unsigned suffixes on decimal/octal/hex, floats with leading/trailing dot (.5, 2.), exponents (1e-2, 1.5E+1, 2e1), f/F suffixes, bool true/false literals, negative literals through unary minus
precision highp float;
precision highp int;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    int dec = 42;
    int oct = 017;          // 15
    int hex = 0x1F;         // 31
    int hexU = 0XaB;        // 171
    uint udec = 7u;
    uint uoct = 010U;       // 8
    uint uhex = 0xffu;      // 255
    float a = .5;
    float b = 2.;
    float c = 1e-2;
    float d = 1.5E+1;       // 15
    float e = 2e1;          // 20
    float f = 0.25f;
    float g = 3.0F;
    bool t = true, fl = false;
    float neg = -1.5e-1;
    vec3 ints = vec3(float(dec), float(oct + hex), float(hexU)) / vec3(42.0, 46.0, 171.0);
    vec3 uints = vec3(float(udec), float(uoct), float(uhex)) / vec3(7.0, 8.0, 255.0);
    float floats = (a * b + c * 10.0 + d / e + f * g + neg) / 2.85;
    vec3 col = texture(u_tex, v_uv).rgb * 0.5;
    col += 0.1 * ints * uints + 0.2 * vec3(floats * v_uv.x, float(t) * v_uv.y, float(fl));
    o_color = vec4(clamp(col, 0.0, 1.0), 1.0);
}
