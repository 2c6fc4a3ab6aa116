#version 300 es
// exercises: ESSL 3.00 outerProduct (vec3 x vec3 and vec2 x vec3 into a mat3x2... non-square) and matrixCompMult on mat3 and mat2x3: a covariance-like colour transform
// pending: E0300 GLSL error: Unknown function 'matrixCompMult' (outerProduct too)
precision highp float;

uniform sampler2D u_tex;
uniform vec3 u_axis;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 c = texture(u_tex, v_uv).rgb;
    vec3 a = normalize(u_axis + vec3(0.1));
    mat3 proj = outerProduct(a, a);
    mat2x3 op23 = outerProduct(c, v_uv);
    mat3 weights = mat3(0.9, 0.1, 0.0, 0.1, 0.8, 0.1, 0.0, 0.1, 0.9);
    mat3 m = matrixCompMult(proj, weights) + mat3(0.5);
    mat2x3 w23 = matrixCompMult(op23, mat2x3(1.0));
    vec3 outc = m * c * 0.6 + w23 * vec2(0.3);
    o_color = vec4(clamp(outc, 0.0, 1.0), 1.0);
}
