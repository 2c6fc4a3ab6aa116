// exercises: GLSL 1.30 rarer loop forms: for (;;) with a break, a variable declared in a while condition (`while (bool more = n < 5)`), a declaration as a for loop's condition, an empty for-init and empty increment, a do-while whose body declares a variable, loops returning from a helper
// pending: E0300 GLSL error: Expected LeftParen, found Identifier("more") (a variable declared in a while condition, `while (bool more = m < 5)`; the for-condition form is accepted)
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
    while (bool more = m < 5) {
        m++;
        acc += 0.02;
    }
    float w = 0.0;
    int k = 0;
    for (; bool go = k < 3; ) {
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
