// exercises: ES 1.00 matrix constructors (mat2/mat3/mat4 from a scalar, from columns, from scalars, mat3 from mat4, mat4 from mat3, mat2 from mat3), column and element indexing, matrix * vector, vector * matrix, matrix * matrix, matrix * scalar, matrix compound assignment
#version 100

uniform mat4 u_modelViewProjection;
uniform float u_angle;

attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec2 a_texcoord;

varying vec3 v_color;
varying vec2 v_uv;

void main()
{
    float c = cos(u_angle), s = sin(u_angle);
    mat2 rot = mat2(c, s, -s, c);                 // column-major scalars
    mat2 scale = mat2(0.9);                       // diagonal
    mat3 basis = mat3(vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), vec3(0.0, 0.0, 1.0));
    mat4 m4 = mat4(basis);                        // mat3 -> mat4, 1.0 on the diagonal
    mat3 back = mat3(m4);                         // mat4 -> mat3
    mat2 small = mat2(back);                      // upper-left 2x2
    mat2 xf = rot * scale * small;
    xf *= 1.0;
    vec2 p = xf * a_position.xy;
    vec2 q = a_position.xy * rot;                 // row vector times matrix (transposed)
    vec3 n = back * a_normal;
    n = n * basis;
    mat4 lift = mat4(1.0);
    lift[3] = vec4(0.0, 0.0, a_position.z, 1.0);  // set the translation column
    lift[0][0] = 0.95;                            // element write
    v_color = vec3(0.5 + 0.5 * q, 0.5) * (0.6 + 0.4 * n.z) + vec3(xf[0][1], xf[1][0], 0.0) * 0.2;
    v_uv = a_texcoord;
    gl_Position = u_modelViewProjection * lift * vec4(p, 0.0, 1.0);
}
