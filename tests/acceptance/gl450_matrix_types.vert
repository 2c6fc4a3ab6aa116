// exercises: #version 450 core non-square matrices (mat2x3, mat3x2, mat4x3, mat3x4, mat2x4) built with column constructors, matrix * matrix and vector * matrix products, transpose of non-square, determinant and inverse of mat2/mat3/mat4, mat4(mat3) and mat3(mat4) conversions, matrix indexing m[i][j]
#version 450 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

uniform mat4 transform;
uniform float angle;

out vec3 vColor;
out vec2 vUv;

void main()
{
    float c = cos(angle), s = sin(angle);
    mat2 rot = mat2(c, s, -s, c);
    mat3x2 affine = mat3x2(rot[0], rot[1], vec2(0.05, -0.05));     // 3 columns of vec2
    vec2 xy = affine * vec3(aPos.xy, 1.0);
    mat2x3 lift = mat2x3(vec3(1.0, 0.0, 0.2), vec3(0.0, 1.0, 0.1));
    vec3 lifted = lift * xy;                                      // vec3
    mat3x4 widen = mat3x4(1.0);                                   // identity in the top 3x3
    vec4 wide = widen * lifted;
    mat4x3 narrow = transpose(widen);                             // mat4x3
    vec3 back = narrow * wide;
    mat2x4 pair = mat2x4(vec4(0.1, 0.2, 0.3, 0.4), vec4(0.4, 0.3, 0.2, 0.1));
    vec2 rowProd = vec4(aUv, 1.0, 0.5) * pair;                    // vector * matrix
    mat3 m3 = mat3(transform) * mat3(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.1, 0.0, 1.0);
    float det = determinant(m3) + determinant(rot) + determinant(transform);
    mat3 im3 = inverse(m3);
    mat2 ir = inverse(rot);
    mat4 m4 = mat4(m3) * inverse(transform);
    vColor = vec3(rowProd, det / 3.0) * 0.5 + vec3(im3[2][0], ir[0][1], m4[3][3]) * 0.25 + 0.25;
    vUv = aUv;
    gl_Position = m4 * vec4(back.xy, 0.0, 1.0);
}
