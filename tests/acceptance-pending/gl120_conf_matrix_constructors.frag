// exercises: GLSL 1.20 matrix constructors: mat3(float) diagonal, mat4(mat3) embedding with identity fill, mat3(mat4) upper-left, mat2(mat3), mat3(vec3, vec3, vec3) columns, mat2(vec4) from a vector's components, mat3x2/mat2x4 from scalars, mat4x3(mat2) non-square from square, mat2x3(mat3x2) non-square to non-square with identity fill, column-major order of scalar arguments
// pending: E0301 validation failed: Composing 0's component type is not expected (mat2(vec4) from one vector)
#version 120

uniform mat4 model;
varying vec2 uv;

void main()
{
    mat3 diag = mat3(0.5);
    mat4 big = mat4(mat3(uv.x, 0.1, 0.2, 0.3, uv.y, 0.4, 0.5, 0.6, 0.7));
    mat3 small = mat3(big);
    mat2 tiny = mat2(small);
    mat3 cols = mat3(vec3(uv, 0.1), vec3(0.2, 0.3, uv.x), vec3(uv.y, 0.4, 0.5));
    mat2 fromVec = mat2(vec4(uv, 1.0 - uv));
    mat3x2 m32 = mat3x2(0.1, 0.2, 0.3, 0.4, uv.x, uv.y);   // three columns of two
    mat2x4 m24 = mat2x4(vec4(uv, 0.5, 0.25), vec2(0.6, 0.7), 0.8, 0.9);
    mat4x3 grown = mat4x3(mat2(uv.y, 0.2, 0.3, uv.x));
    mat2x3 reshaped = mat2x3(m32);
    mat4 id = mat4(model);

    vec3 col = vec3(0.0);
    col.r = diag[1][1] * 0.4 + big[3][3] * 0.2 + big[0][0] * 0.3 + small[1][1] * 0.1;
    col.g = tiny[0][1] * 0.5 + cols[2][0] * 0.4 + fromVec[1][0] * 0.3 + m32[2][1] * 0.2 + id[1][1] * 0.05;
    col.b = m24[1][1] * 0.3 + m24[0][2] * 0.2 + grown[1][0] * 0.4 + grown[2][2] * 0.2 + grown[3][0] * 0.3
          + reshaped[1][1] * 0.3 + reshaped[0][2] * 0.1 + reshaped[1][2] * 0.1;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
