// exercises: GLSL 1.10 loops with constant bounds: for with int and float counters, while, do-while, nested loops, break and continue, a loop counter declared in the for-init, loop-carried accumulators
#version 110

uniform sampler2D palette;

varying vec2 uv;
varying vec3 seed;

void main()
{
    vec3 acc = vec3(0.0);
    for (int i = 0; i < 6; i++) {
        if (i == 2)
            continue;                       // skip one term
        acc += seed * (0.12 / float(i + 1));
    }

    float f = 0.0;
    for (float t = 0.0; t < 1.0; t += 0.25)
        f += t * uv.x;

    vec3 tex = texture2D(palette, uv * 0.8 + 0.1).rgb;   // sampled before the data-dependent loop

    int n = 0;
    float x = uv.y + 0.1;
    while (n < 8) {                         // halve until small: a data-dependent exit
        if (x < 0.05)
            break;
        x *= 0.5;
        n++;
    }

    int k = 0;
    vec2 p = uv;
    do {
        p = p * 0.8 + 0.1;
        k++;
    } while (k < 3);

    float grid = 0.0;
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
            grid += float(a * b) / 12.0;

    vec3 color = acc + 0.2 * vec3(f, float(n) / 8.0, grid * 0.3) + 0.3 * tex + 0.1 * vec3(p, 0.5);
    gl_FragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
