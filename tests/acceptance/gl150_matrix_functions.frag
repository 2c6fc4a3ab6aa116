// exercises: GLSL 1.50 matrix built-ins transpose, determinant, inverse on mat2/mat3/mat4, non-square mat2x3/mat3x2/mat4x3/mat3x4/mat2x4/mat4x2 with their products, matrix from matrix constructors, column and element indexing m[i][j], vector * matrix
#version 150

uniform float angle;
uniform vec3 scale;

in vec2 uv;
out vec4 fragColor;

void main()
{
    float c = cos(angle), s = sin(angle);
    mat2 rot = mat2(c, s, -s, c);
    mat3 m3 = mat3(scale.x + 0.5, 0.1, 0.0,
                   0.2, scale.y + 0.5, 0.1,
                   0.0, 0.3, scale.z + 0.5);
    mat4 m4 = mat4(m3);
    m4[3] = vec4(0.1, -0.2, 0.05, 1.0);

    mat3 im3 = inverse(m3);
    mat2 irot = inverse(rot);
    mat4 im4 = inverse(m4);
    float det = determinant(m3) + determinant(rot) * 0.1 + determinant(m4) * 0.05;

    vec2 p = irot * (rot * (uv - 0.5));            // back to where it was
    vec3 q = im3 * (m3 * vec3(uv, 1.0));
    vec4 w = im4 * (m4 * vec4(uv, 0.5, 1.0));

    mat2x3 a = mat2x3(0.2, 0.3, 0.4, 0.5, 0.6, 0.7);
    mat3x2 b = transpose(a);
    mat3 ab = a * b;                                 // 2 columns of vec3 times 3 columns of vec2
    mat4x3 e = mat4x3(m4);
    mat3x4 et = transpose(e);
    mat2x4 f = mat2x4(vec4(uv, 0.1, 0.2), vec4(0.3, uv.yx, 0.4));
    mat4x2 ft = transpose(f);
    vec4 fv = f * vec2(0.5, 0.5);
    vec2 fr = vec4(0.25) * f;                        // row vector times matrix

    vec3 col = vec3(p + 0.5, q.z * 0.5);
    col += 0.1 * vec3(ab[0][0], ab[1][1], ab[2][2]);
    col += 0.05 * (et * vec3(1.0)).xyz + 0.05 * vec3(ft[1], fv.w) + 0.05 * vec3(fr, w.x);
    col *= 0.6 + 0.1 * det;
    col = transpose(m3)[1] * 0.05 + col;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
