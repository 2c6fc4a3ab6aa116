// exercises: GLSL 1.10 square matrices: mat2/mat3/mat4 constructors (diagonal from a scalar, from columns, from scalars), column and element access m[i], m[i][j], m[i].yx, matrix * vector, vector * matrix, matrix * matrix, matrix * scalar, matrix + matrix, column assignment, matrix equality
#version 110

uniform mat3 colorMatrix;   // identity from the application
uniform float angle;

varying vec2 uv;
varying vec3 color;

void main()
{
    float c = cos(angle), s = sin(angle);
    mat2 rot = mat2(c, s, -s, c);                  // column-major scalars
    mat2 scale = mat2(1.25);                        // diagonal
    vec2 p = rot * scale * (uv - 0.5) + 0.5;        // mat * mat * vec
    vec2 q = (uv - 0.5) * rot;                      // vec * mat (the transpose rotation)

    mat3 m = mat3(vec3(0.8, 0.1, 0.1), vec3(0.1, 0.7, 0.2), vec3(0.1, 0.2, 0.7));
    m[2] = m[2] * 0.9 + vec3(0.0, 0.0, 0.1);        // column write
    m[0][1] = 0.15;                                 // element write
    vec3 graded = colorMatrix * (m * color);
    vec3 transposed = color * m;

    mat4 t = mat4(1.0);
    t[3] = vec4(0.1, -0.05, 0.0, 1.0);              // a translation column
    mat4 sum = t + mat4(0.0) * 2.0;
    vec4 moved = sum * vec4(p, 0.0, 1.0);

    vec3 outColor = 0.6 * graded + 0.2 * transposed;
    outColor.rg += 0.2 * moved.xy + 0.1 * vec2(q.x + 0.5, m[1].zy.x);
    if (m == mat3(m[0], m[1], m[2]) && t != mat4(1.0))
        outColor.b += 0.05;
    gl_FragColor = vec4(clamp(outColor, 0.0, 1.0), 1.0);
}
