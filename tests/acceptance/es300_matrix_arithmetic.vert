#version 300 es
// exercises: ESSL 3.00 matrix arithmetic operators: matrix + matrix, matrix - matrix, matrix * scalar, matrix / scalar, scalar * matrix, unary minus on a matrix, ++ and -- on a matrix, compound += -= *= /= on matrices, component-wise matrix / matrix, column swizzles m[1].yx
uniform mat4 u_modelViewProjection;
uniform float u_blend;

in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

out vec3 v_color;
out vec2 v_uv;

void main() {
    mat3 a = mat3(1.0);
    mat3 b = mat3(0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0);   // 90 degree turn about z
    mat3 sum = a + b;
    mat3 diff = sum - b;                    // == a
    mat3 scaled = 2.0 * diff / 2.0;         // == a
    mat3 neg = -b;
    mat3 ramp = mat3(2.0);
    ramp++;                                  // 3 on the diagonal, 1 elsewhere
    ramp--;                                  // back to 2 on the diagonal, 0 elsewhere
    ramp /= 2.0;                             // identity
    mat3 blend = a * (1.0 - u_blend) + b * u_blend;
    blend += mat3(0.0);
    blend -= mat3(0.0);
    blend *= scaled;
    mat2 q = mat2(4.0, 2.0, 2.0, 4.0) / mat2(2.0, 2.0, 2.0, 2.0);   // component-wise: (2,1,1,2)
    vec3 p = blend * ramp * a_position;
    vec3 n = neg * a_normal;
    v_color = vec3(0.5 + 0.25 * n.xy + 0.1 * vec2(q[1].yx), 0.5 + 0.25 * (q[0][0] - 1.0));
    v_uv = a_texcoord;
    gl_Position = u_modelViewProjection * vec4(p, 1.0);
}
