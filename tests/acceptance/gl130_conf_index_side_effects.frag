// exercises: GLSL 1.30 increments and compound assignment through computed indices: v[k]++ with a dynamic k, a[i++] = ... with the increment applied once, a[i] *= after it, m[c][r] -= with loop indices, an index expression with a side effect (a call) in a plain read
#version 130

in vec2 uv;
out vec4 fragColor;

int calls = 0;
int next()
{
    calls++;
    return calls;
}

void main()
{
    float a[4] = float[4](0.1, 0.2, 0.3, 0.4);
    a[1] += uv.x;
    int k = int(uv.y * 3.9);           // 0..3
    vec4 v = vec4(0.1, 0.2, 0.3, 0.4);
    v[k]++;
    int i = 2;
    a[i++] = uv.y;                     // a[2], then i == 3
    a[i] *= 0.5;                       // a[3]
    mat3 m = mat3(1.0);
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            m[c][r] -= float(c + r) * 0.1;
    float read = a[next()];            // a[1], calls == 1
    vec3 col;
    col.r = a[1] * 0.4 + read * 0.2 + float(calls) * 0.1;
    col.g = a[2] * 0.5 + a[3] + (v[0] + v[1] + v[2] + v[3] - 1.0) * 0.2;
    col.b = m[2][2] * 0.5 + m[0][1] + float(i) * 0.05;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
