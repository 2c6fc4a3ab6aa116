// exercises: GLSL 1.30 rarer loop forms: for (;;) with a break, while (true) with a break, a for loop with an empty init and an empty increment, a do-while whose body declares a variable, loops returning from a helper
#version 130

int firstAbove(float threshold)
{
    for (int i = 0; ; i++) {
        if (float(i) * 0.125 > threshold || i >= 8)
            return i;
    }
    return 0;
}

in vec2 uv;
out vec4 fragColor;

void main()
{
    int n = 0;
    float acc = 0.0;
    for (;;) {
        acc += 0.05;
        if (++n >= 4)
            break;
    }
    int m = 0;
    while (true) {
        if (m >= 5)
            break;
        m++;
        acc += 0.02;
    }
    float w = 0.0;
    int k = 0;
    for (; k < 3; ) {
        w += float(k) * 0.1;
        k++;
    }
    int d = 0;
    do {
        float step = 0.01 * float(d);
        acc += step;
        d++;
    } while (d < 3);
    int above = firstAbove(uv.x * 0.9);
    vec3 c = vec3(acc, w, float(above) / 8.0);
    c = c * 0.7 + vec3(uv, 0.2) * 0.3;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
