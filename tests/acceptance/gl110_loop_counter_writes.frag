// exercises: GLSL 1.10 desktop loops whose counter changes in the body (i += 2 inside a for, skipping iterations), a for loop with an empty condition-free init and a decrementing counter, a float accumulator over an integer-counted loop, a loop bound from a const expression
#version 110

const int N = 3 * 4;

varying vec3 color;
varying vec2 uv;

void main()
{
    float hits = 0.0;
    for (int i = 0; i < N; i++) {
        if (i == 1 || i == 6)
            i += 2;                        // skips two iterations each time
        hits += 1.0;                       // 12 - 4 = 8 runs
    }

    int j = 10;
    float down = 0.0;
    for (; j > 0; j -= 3)                  // j = 10, 7, 4, 1
        down += float(j) * 0.01;           // 0.22

    float sum = 0.0;
    for (int k = 0; k < 8; k++)
        sum += 0.125 * uv.x;               // 8 equal steps

    vec3 c = color * 0.5 + vec3(hits / 16.0, down, sum * 0.5) * 0.5 + vec3(float(j) * -0.02);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
