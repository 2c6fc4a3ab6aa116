// exercises: GLSL 1.20 matrixCompMult on mat2/mat3/mat4 and non-square mat2x3 (component-wise product, unlike *), outerProduct of vec2/vec3/vec4 giving square and non-square matrices (vec3 x vec2 -> mat2x3)
// pending: E0300 GLSL error: Unknown function 'matrixCompMult' (outerProduct likewise)
#version 120

varying vec2 uv;

void main()
{
    mat2 a = mat2(uv.x, 0.5, 0.25, uv.y);
    mat2 cm2 = matrixCompMult(a, mat2(2.0, 0.5, 4.0, 1.0));
    mat3 cm3 = matrixCompMult(mat3(uv.x), mat3(0.8));
    mat4 cm4 = matrixCompMult(mat4(0.5), mat4(uv.y));
    mat2x3 cmn = matrixCompMult(mat2x3(0.1, 0.2, 0.3, 0.4, 0.5, 0.6), mat2x3(uv.x));
    mat2 op2 = outerProduct(uv, vec2(0.5, 1.0));             // op2[c][r] = uv[r] * w[c]
    mat3 op3 = outerProduct(vec3(uv, 0.5), vec3(0.2, 0.4, 0.6));
    mat4 op4 = outerProduct(vec4(0.5), vec4(uv, uv));
    mat2x3 opn = outerProduct(vec3(uv, 0.3), vec2(0.5, 0.9)); // 2 columns of 3
    vec3 col;
    col.r = cm2[0][0] * 0.4 + cm2[1][0] * 0.3 + cm3[1][1] * 0.2 + cmn[1][1] * 0.2;
    col.g = cm4[2][2] * 0.5 + op2[1][0] * 0.3 + op3[2][1] * 0.4;
    col.b = op4[3][1] * 0.5 + opn[1][2] * 0.5 + opn[0][1] * 0.3;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
