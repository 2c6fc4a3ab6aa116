// exercises: GLSL 1.30 indexing vectors and matrices with non-constant integers: v[i] read and written in loops, m[i][j] with both indices from loop counters, an index computed from a varying (kept in range by clamp), a uniform array indexed by a computed int, arrays of vectors indexed then swizzled
#version 130

uniform vec3 palette[4];
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec4 v = vec4(uv, 1.0 - uv);
    vec4 w;
    for (int i = 0; i < 4; i++)
        w[3 - i] = v[i];                        // reversed
    mat3 m;
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            m[c][r] = float(c * 3 + r) / 8.0;
    int k = clamp(int(uv.x * 4.0), 0, 3);
    int j = clamp(int(uv.y * 3.0), 0, 2);
    vec3 pick = palette[k];
    float e = m[j][k % 3];
    vec2 corners[3] = vec2[3](vec2(0.1, 0.2), vec2(0.5, 0.9), vec2(0.8, 0.3));
    vec3 col = pick * 0.5 + vec3(w.x, w.w, e) * 0.3 + vec3(corners[j].yx, 0.0) * 0.2;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
