// exercises: #version 420 core switch on a uniform int with fall-through, a default label and a braced case, do-while, while with break, for with continue, nested loops with constant bounds, loop-carried ints
// pending: E0218 a `switch` case of the frag stage falls through to the next (case 1 falling into case 2)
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
    case 1:
        tint.r = 0.8;
        // fall through
    case 2: {
        tint.g *= 0.7;
        break;
    }
    default:
        tint = vec3(0.2, 0.4, 0.9);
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
