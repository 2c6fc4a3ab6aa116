// exercises: GLSL 1.30 writes through indices known only at run time: a local float array (arr[k] = ...), a vector component (v[k] = ...), a matrix column and element (m[k] = ..., m[k][j] += ...), an array member of a struct, a global array written by a helper, with reads back through other run-time indices
#version 130

struct Histogram {
    float bins[4];
    int total;
};

float history[3];

void record(int slot, float value) { history[slot] = value; }

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    int k = int(uv.x * 4.0);                    // 0..3
    int j = int(uv.y * 3.0);                    // 0..2
    float arr[4] = float[4](0.1, 0.2, 0.3, 0.4);
    arr[k] = 0.9;
    vec4 v = vec4(0.2);
    v[k] = 0.8;
    mat3 m = mat3(0.1);
    m[j] = vec3(0.3, 0.5, 0.7);
    m[j][k % 3] += 0.2;
    Histogram h;
    for (int i = 0; i < 4; i++)
        h.bins[i] = 0.0;
    h.total = 0;
    vec3 t = texture(image, uv).rgb;
    int bin = int(clamp(dot(t, vec3(0.333)) * 4.0, 0.0, 3.0));
    h.bins[bin] += 1.0;
    h.total++;
    for (int i = 0; i < 3; i++)
        record(i, float(i) * 0.1);
    record(j, 0.6);
    vec3 c = vec3(arr[3 - k], v[(k + 1) % 4], m[j][(k + 2) % 3]) * 0.6
           + vec3(h.bins[bin] / float(h.total), history[(j + 1) % 3], history[j]) * 0.2
           + t * 0.2;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
