// exercises: GLSL 1.30 loops: for with int and uint counters, while, do-while, continue, break on a computed condition, nested loops with constant bounds, a loop counter shadowing an outer name, an iterated function system (bounded iterations)
#version 130

uniform int iterations;

in vec2 uv;
out vec4 fragColor;

void main()
{
    // a small Julia set, at most 24 steps
    vec2 z = (uv - 0.5) * 2.6;
    vec2 c = vec2(-0.4, 0.6);
    int escape = 24;
    for (int i = 0; i < 24; ++i) {
        z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;
        if (dot(z, z) > 4.0) {
            escape = i;
            break;
        }
    }

    float sum = 0.0;
    int k = 0;
    while (k < 8) {
        k++;
        if (k % 3 == 0)
            continue;
        sum += 1.0 / float(k);
    }

    float prod = 1.0;
    int j = iterations;
    do {
        prod *= 0.9;
        j--;
    } while (j > 0);

    float taps = 0.0;
    for (uint a = 0u; a < 3u; a++)
        for (int i = 0; i < 2; i++)
            taps += float(a) * 0.05 + float(i) * 0.02;

    float t = float(escape) / 24.0;
    vec3 col = vec3(t, t * t, sqrt(t)) * 0.7 + vec3(sum * 0.05, prod * 0.2, taps * 0.2);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
