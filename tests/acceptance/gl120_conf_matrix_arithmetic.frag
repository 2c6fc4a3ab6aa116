// exercises: GLSL 1.20 matrix arithmetic: matrix + matrix, matrix - scalar and scalar * matrix (component-wise), matrix / matrix and matrix / scalar (component-wise), unary -matrix, matrix * matrix (linear-algebraic), *= on a matrix by a matrix and on a vector by a matrix (v *= m is v = v * m), matrix == and !=
#version 120

uniform mat3 basis;
varying vec2 uv;

void main()
{
    mat3 a = mat3(uv.x, 0.1, 0.2,
                  0.3, uv.y, 0.1,
                  0.2, 0.3, 0.5);
    mat3 b = mat3(0.5);
    mat3 sum = a + b;
    mat3 minusS = a - 0.1;
    mat3 scaled = 2.0 * a;
    mat3 quot = a / mat3(2.0, 2.0, 2.0, 4.0, 4.0, 4.0, 1.0, 1.0, 1.0);
    mat3 byS = a / 4.0;
    mat3 neg = -a;
    mat3 prod = a * b;
    mat3 acc = a;
    acc *= basis;              // basis is the identity here
    vec3 v = vec3(uv, 1.0);
    v *= a;                    // v = v * a
    bool same = acc == a && prod == a * 0.5;
    bool differ = sum != a;

    vec3 col;
    col.r = 0.4 * sum[0][0] + 0.3 * minusS[1][1] + 0.2 * scaled[2][1];
    col.g = 0.5 * quot[1][1] + 0.4 * byS[0][0] + 0.2 * (neg[2][2] + 0.5) + 0.2 * prod[1][0];
    col.b = 0.3 * v.x + 0.2 * v.z + (same && differ ? 0.0 : 1.0);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
