// exercises: GLSL 1.30 a compound assignment through an index with a side effect, a[next()] += x: the index expression is evaluated once (the same element is read and written, and next() runs once), on an array and on a vector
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
    a[next()] += uv.x;                 // a[1] = 0.2 + uv.x; calls == 1
    vec4 v = vec4(0.1, 0.2, 0.3, 0.4);
    v[next()] *= 2.0;                  // v[2] = 0.6; calls == 2
    fragColor = vec4(a[1] * 0.5 + a[2] * 0.5, v[2] * 0.5 + v[3] * 0.5, float(calls) * 0.25, 1.0);
}
