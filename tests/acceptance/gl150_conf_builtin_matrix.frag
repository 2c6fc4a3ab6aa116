// exercises: GLSL 1.50 matrix built-ins: transpose of mat2/mat3/mat4 and of non-square mat2x3/mat4x2, determinant of mat2/mat3/mat4, inverse of mat2/mat3/mat4 (well-conditioned matrices built from the inputs), m * inverse(m) = identity shown as colour, matrix equality ==
#version 150

uniform mat3 normalMatrix;
in vec2 uv;
out vec4 fragColor;

void main()
{
    mat2 a = mat2(1.0 + uv.x, 0.3, 0.2, 1.0 + uv.y);
    mat3 b = mat3(1.5, uv.x, 0.1,
                  0.2, 1.2, uv.y,
                  0.1, 0.3, 1.0 + uv.x * uv.y);
    mat4 c = mat4(2.0, 0.1, 0.0, 0.2,
                  uv.y, 1.5, 0.1, 0.0,
                  0.0, uv.x, 1.8, 0.1,
                  0.3, 0.0, 0.2, 1.0);
    mat2 at = transpose(a);
    mat3 bt = transpose(b);
    mat4 ct = transpose(c);
    mat3x2 nt = transpose(mat2x3(uv.x, 0.1, 0.2, 0.3, uv.y, 0.4));
    mat2x4 mt = transpose(mat4x2(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, uv.x));
    float da = determinant(a);
    float db = determinant(b);
    float dc = determinant(c);
    mat2 ia = inverse(a);
    mat3 ib = inverse(b);
    mat4 ic = inverse(c);
    mat3 idb = b * ib;
    vec4 v = ic * (c * vec4(uv, 0.5, 1.0));          // back to (uv, 0.5, 1)
    bool same = transpose(bt) == b;

    vec3 col;
    col.r = 0.25 * (da - 1.0) + 0.1 * (db - 1.5) + 0.05 * (dc - 4.0) + 0.3 * at[0][1] + 0.2 * nt[2][1];
    col.g = 0.4 * v.x + 0.3 * ia[1][1] + 0.2 * (idb[0][0] + idb[1][1] + idb[2][2] - 2.0) + 0.1 * mt[1][3];
    col.b = 0.4 * v.y + 0.2 * ib[2][2] + 0.2 * ct[2][1] + 0.1 * normalMatrix[2][2] + (same ? 0.0 : 1.0);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
