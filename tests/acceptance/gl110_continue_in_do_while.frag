// exercises: GLSL 1.10 continue inside do-while (jumps to the loop condition, which still runs) and inside while (the counter update placed before the continue), break from a nested loop leaving the outer one running, a loop counter used after its loop
#version 110

varying vec2 uv;
varying vec3 color;

void main()
{
    int i = 0;
    float odd = 0.0;
    do {
        i++;
        if (i == 2 || i == 4)
            continue;                 // goes to the condition: i < 6 is still tested
        odd += 0.1;
    } while (i < 6);                  // i = 6, odd = 0.4

    int j = 0;
    float w = 0.0;
    while (j < 5) {
        j++;
        if (j == 3)
            continue;
        w += float(j) * 0.02;         // 1 + 2 + 4 + 5 = 12 -> 0.24
    }

    float grid = 0.0;
    for (int a = 0; a < 4; a++) {
        for (int b = 0; b < 4; b++) {
            if (b > a)
                break;                // only the inner loop ends
            grid += 0.025;            // 1 + 2 + 3 + 4 = 10 -> 0.25
        }
    }

    vec3 c = color * 0.5 + vec3(odd, w, grid) * (0.5 + 0.5 * uv.x) + vec3(float(i + j) * 0.01);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
