#version 320 es
// exercises: ESSL 3.20 `precise` qualifier on locals and an out parameter, fma() built-in (scalar and vec3), compensated (Kahan-style) summation kept exact by precise, polynomial evaluation with Horner's scheme through fma
// pending: E0300 GLSL error: Unknown type: precise
precision highp float;

uniform sampler2D u_tex;
uniform float u_k;

in vec2 v_uv;
out vec4 o_color;

void horner(float x, out precise float y) {
    // 1 + x + x^2/2 + x^3/6 (exp approximation)
    y = fma(fma(fma(1.0 / 6.0, x, 0.5), x, 1.0), x, 1.0);
}

void main() {
    precise float sum = 0.0;
    precise float comp = 0.0;
    for (int i = 0; i < 8; i++) {
        float term = (v_uv.x + float(i)) * 0.0625;
        precise float y = term - comp;
        precise float t = sum + y;
        comp = (t - sum) - y;
        sum = t;
    }
    float e;
    horner(v_uv.y - 0.5, e);
    vec3 tex = texture(u_tex, v_uv).rgb;
    precise vec3 lit = fma(tex, vec3(0.6 + 0.2 * u_k), vec3(0.1));
    vec3 c = lit * (0.6 + 0.1 * sum) + vec3(0.1 * (e - 0.6));
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
