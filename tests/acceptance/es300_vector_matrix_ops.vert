#version 300 es
// exercises: ESSL 3.00 vector/matrix compound and mixed constructors: vec2 *= mat2 (row vector, v = v * m), mat3 *= mat3 (m = m * n order), mat3(mat2x3) and mat2(mat3x2) conversions (identity fill), mat3 from mixed vec2/float/vec4/vec2 arguments, vec4(mat2), dynamic vector and matrix element writes v[i] and m[i][j]
uniform mat4 u_modelViewProjection;
uniform float u_angle;
uniform int u_index;

in vec3 a_position;
in vec2 a_texcoord;

out vec3 v_color;
out vec2 v_uv;

void main() {
    float c = cos(u_angle), s = sin(u_angle);
    mat2 rot = mat2(c, s, -s, c);
    vec2 p = a_position.xy;
    p *= rot;                                   // p = p * rot: rotates by -angle
    mat3 m = mat3(1.0);
    mat3 shear = mat3(1.0, 0.0, 0.0, 0.3, 1.0, 0.0, 0.0, 0.0, 1.0);
    mat3 scale = mat3(0.8, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    m *= shear;                                 // m = m * shear
    m *= scale;                                 // m = shear * scale
    mat2x3 m23 = mat2x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
    mat3 fromNonSquare = mat3(m23);             // third column (0, 0, 1)
    mat3x2 m32 = mat3x2(0.5);
    mat2 fromM32 = mat2(m32);                   // 0.5 on the diagonal
    mat3 mixed = mat3(vec2(1.0, 0.0), 0.0, vec4(0.0, 1.0, 0.0, 0.0), vec2(0.0, 1.0));
    vec4 flat4 = vec4(rot);                     // (c, s, -s, c)
    vec3 picked = vec3(0.0);
    picked[u_index % 3] = 1.0;                  // dynamic vector write
    mat3 dyn = mat3(0.0);
    dyn[u_index % 3][(u_index + 1) % 3] = 0.5;  // dynamic matrix element write
    vec3 q = m * vec3(p, 1.0);
    v_color = 0.5 + 0.5 * vec3(q.xy - p, 0.0) + 0.05 * vec3(fromNonSquare[2].z, fromM32[1][1], mixed[2][2]);
    v_color += 0.1 * vec3(flat4.yz, float(3)) * 0.2 + 0.1 * (picked + dyn[u_index % 3]);
    v_uv = a_texcoord;
    gl_Position = u_modelViewProjection * vec4(q.xy, a_position.z, 1.0);
}
