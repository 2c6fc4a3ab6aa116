// exercises: GLSL 1.30 modf with an out parameter (integer and fractional parts of a tiling coordinate), matrixCompMult on mat3, outerProduct of two vec3
// pending: E0300 GLSL error: Unknown function 'modf' (also outerProduct, matrixCompMult)
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 whole;
    vec2 part = modf(uv * 3.5, whole);
    mat3 a = outerProduct(vec3(uv, 0.5), vec3(0.5, uv.yx));
    mat3 b = matrixCompMult(a, mat3(2.0));
    vec3 c = vec3(part, whole.x * 0.25) * 0.7 + 0.3 * vec3(b[0][0], b[1][1], b[2][2]);
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
