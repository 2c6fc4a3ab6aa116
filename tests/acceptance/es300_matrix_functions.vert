#version 300 es
// exercises: ESSL 3.00 matrix built-ins and non-square matrices: transpose (square and mat2x3/mat3x2), determinant of mat2/mat3/mat4, inverse of mat2/mat3/mat4, mat2x3/mat3x2/mat4x3/mat3x4/mat2x4/mat4x2 constructors and products, normal matrix as transpose(inverse(mat3(model)))
uniform mat4 u_model;
uniform mat4 u_viewProjection;
uniform float u_skew;

in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

out vec3 v_normal;
out vec3 v_color;
out vec2 v_uv;

void main() {
    mat3 normalMatrix = transpose(inverse(mat3(u_model)));
    v_normal = normalMatrix * a_normal;
    mat2 shear = mat2(1.0, 0.0, u_skew * 0.2, 1.0);
    mat2 unshear = inverse(shear);
    mat3x2 proj2 = mat3x2(1.0, 0.0, 0.0, 1.0, 0.0, 0.0);   // 3 columns, 2 rows: drop z
    mat2x3 lift = transpose(proj2);                         // 2 columns, 3 rows
    vec2 flat2 = proj2 * a_position;
    vec3 back3 = lift * (unshear * (shear * flat2));
    mat4x3 m43 = mat4x3(u_model);
    mat3x4 m34 = transpose(m43);
    mat2x4 m24 = mat2x4(vec4(1.0, 0.0, 0.0, 0.0), vec4(0.0, 1.0, 0.0, 0.0));
    mat4x2 m42 = transpose(m24);
    vec2 back2 = m42 * (m24 * flat2);
    float d2 = determinant(shear);
    float d3 = determinant(mat3(u_model));
    float d4 = determinant(inverse(u_model));
    vec3 p = m43 * vec4(back3.xy * 0.5 + back2 * 0.5, a_position.z, 1.0);
    vec3 q = vec4(1.0, 0.0, 0.0, 0.0) * m34;
    v_color = vec3(d2 * 0.5, d3 * 0.6, d4 * 0.7) + 0.1 * q + vec3(a_texcoord, 0.0) * 0.2;
    v_uv = a_texcoord;
    gl_Position = u_viewProjection * vec4(p, 1.0);
}
