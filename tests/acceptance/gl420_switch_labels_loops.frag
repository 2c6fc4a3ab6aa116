// exercises: #version 420 core switch on a uniform int with several labels on one case, a default label in the middle and a braced case ending in break, do-while, while(true) with break, for with continue, nested loops with constant bounds, loop-carried ints
#version 420 core
layout(binding = 0) uniform sampler2D image;
uniform int mode;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec3 c = texture(image, vUv).rgb;
    vec3 tint = vec3(1.0);
    switch (mode) {
    case 0:
        tint = vec3(0.5);
        break;
    default:
        tint = vec3(0.2, 0.4, 0.9);
        break;
    case 1:
    case 2: {
        tint.r = 0.8;
        tint.g *= 0.7;
        break;
    }
    case 3:
        tint.b = 0.6;
        break;
    }

    float acc = 0.0;
    int n = 0;
    do {
        acc += 0.1 * float(n);
        n++;
    } while (n < 4);                              // acc = 0.6

    int steps = 0;
    while (true) {
        steps += 2;
        if (steps >= 6)
            break;
    }

    float ring = 0.0;
    for (int i = 0; i < 5; ++i) {
        if (i == 2)
            continue;
        for (int j = 0; j < 2; j++)
            ring += float(i + j) * 0.01;
    }
    FragColor = vec4(c * tint * (0.6 + acc * 0.3) + vec3(ring, float(steps) * 0.02, 0.0), 1.0);
}
