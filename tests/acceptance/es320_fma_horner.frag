#version 320 es
// exercises: ESSL 3.20 fma() built-in (core in 3.20) on float and vec3: polynomial evaluation with Horner's scheme (an exp approximation), fused scale-and-bias of a texture colour, compensated summation written without precise
precision highp float;

uniform sampler2D u_tex;
uniform float u_k;

in vec2 v_uv;
out vec4 o_color;

float horner(float x) {
    // 1 + x + x^2/2 + x^3/6
    return fma(fma(fma(1.0 / 6.0, x, 0.5), x, 1.0), x, 1.0);
}

void main() {
    float sum = 0.0;
    for (int i = 0; i < 8; i++)
        sum = fma(v_uv.x + float(i), 0.0625, sum);
    float e = horner(v_uv.y - 0.5);
    vec3 tex = texture(u_tex, v_uv).rgb;
    vec3 lit = fma(tex, vec3(0.6 + 0.2 * u_k), vec3(0.1));
    vec3 c = lit * (0.6 + 0.1 * sum) + vec3(0.1 * (e - 0.6));
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
