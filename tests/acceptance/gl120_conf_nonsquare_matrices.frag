// exercises: GLSL 1.20 non-square matrix types mat2x3, mat3x2, mat2x4, mat4x2, mat3x4, mat4x3 (and matNxN spellings mat2x2/mat3x3/mat4x4), products whose shapes chain (mat3x2 * mat2x3 -> mat2, mat2x3 * mat3x2 -> mat3), transpose of non-square, matrix + matrix and scalar * matrix on non-square, non-square * vector
#version 120

uniform float gain;
varying vec2 uv;

void main()
{
    mat2x3 a = mat2x3(uv.x, 0.2, 0.1,
                      0.3, uv.y, 0.4);
    mat3x2 b = mat3x2(0.5, 0.1,
                      0.2, 0.6,
                      uv.y, 0.3);
    mat2x2 ab = b * a;            // mat3x2 * mat2x3: 2 columns of 2
    mat3x3 ba = a * b;            // mat2x3 * mat3x2: 3 columns of 3
    mat3x2 at = transpose(a);
    mat3x2 sum = at + b * gain;
    mat2x4 c = mat2x4(0.1, 0.2, 0.3, 0.4, uv.x, uv.y, 0.5, 0.6);
    mat4x2 ct = transpose(c);
    vec4 cv = c * vec2(0.5, 0.5);
    vec2 ctv = ct * vec4(0.25);
    mat3x4 d = mat3x4(0.2);
    mat4x3 e = mat4x3(0.3);
    mat4x4 de = d * e;
    mat4 de2 = de;

    vec3 col;
    col.r = 0.5 * ab[0][0] + 0.5 * ab[1][1] + 0.2 * ba[2][2];
    col.g = 0.4 * sum[2][0] + 0.4 * sum[1][1] + 0.3 * cv.y + 0.2 * ctv.x;
    col.b = 0.8 * de2[0][0] + 0.5 * de[3][3] + 0.3 * cv.z;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
