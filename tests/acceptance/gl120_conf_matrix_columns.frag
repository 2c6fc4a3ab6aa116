// exercises: GLSL 1.20 matrix indexing m[column][row], a column as a vector m[c] read with a swizzle (m[2].zy), assignment to one column and to one element m[c][r], dynamic column index from a loop, matrix built by columns then read by rows, non-square matrix indexing
#version 120

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec4 t = texture2D(tex, uv);
    mat3 m = mat3(0.0);
    m[0] = vec3(uv, 0.1);
    m[1] = t.rgb;
    m[2] = vec3(0.3, 0.6, 0.9);
    m[2] = vec3(m[2].x, m[2].zy);  // swap two elements of column 2
    m[1][2] = uv.x * uv.y;         // column 1, row 2

    // read row 1 through every column
    vec3 row1;
    for (int c = 0; c < 3; c++)
        row1[c] = m[c][1];

    mat2x3 ns = mat2x3(m[0], m[1]);
    float e = ns[1][0] + ns[0].z;

    vec3 col = vec3(0.3 * row1.x + 0.4 * row1.y + 0.3 * row1.z,
                    0.5 * m[2][1] + 0.5 * m[1][2],
                    0.5 * e + 0.5 * m[2].z);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
