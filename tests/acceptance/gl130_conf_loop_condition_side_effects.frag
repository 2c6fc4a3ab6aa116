// exercises: GLSL 1.30 loop conditions with side effects: while (i++ < n) (the increment runs once more than the body), do { } while (--k > 0), a for loop with an empty body whose comma-separated increment does the work, a for condition calling a function that counts its calls
#version 130

uniform int count;
in vec2 uv;
out vec4 fragColor;

int checks = 0;
bool more(int i, int n)
{
    checks++;
    return i < n;
}

void main()
{
    int i = 0;
    float w = 0.0;
    while (i++ < count + 2)            // count is 1..3: the body runs count + 2 times
        w += 0.05;
    // i == count + 3 here
    int k = 3;
    float d = 0.0;
    do {
        d += uv.x * 0.1;
    } while (--k > 0);                 // the body runs 3 times, k == 0
    float x = 0.0;
    int j;
    for (j = 0; j < 5; x += 0.05, j++)
        ;
    float y = 0.0;
    for (int m = 0; more(m, 4); m++)
        y += uv.y * 0.05;
    // checks == 5: four true and one false
    vec3 col = vec3(w + float(i) * 0.05, d + x + float(k), y + float(checks) * 0.05 + float(j) * 0.02);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
