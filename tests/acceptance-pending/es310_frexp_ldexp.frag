#version 310 es
// exercises: ESSL 3.10 frexp (scalar and vec2, out ivec exponent) and ldexp (scalar and vec3 with ivec3), a mantissa/exponent false-colour visualisation of a value range
// pending: E0300 GLSL error: Unknown function 'frexp'
precision highp float;
precision highp int;

uniform float u_scale;

in vec2 v_uv;
out vec4 o_color;

void main() {
    float v = 0.01 + v_uv.x * (4.0 + 8.0 * u_scale);
    int e;
    float m = frexp(v, e);                  // m in [0.5, 1)
    ivec2 e2;
    vec2 m2 = frexp(vec2(v_uv.y + 0.1, 3.0 * v_uv.x + 0.2), e2);
    float back = ldexp(m, e);               // == v
    vec3 scaled = ldexp(vec3(0.5, 0.75, 1.0), ivec3(e2, -1));
    vec3 c = vec3((m - 0.5) * 2.0, float(e + 7) / 12.0, back / (v + 1e-6) * 0.5);
    c = mix(c, vec3(m2, 0.0) + scaled * 0.1, 0.3);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
