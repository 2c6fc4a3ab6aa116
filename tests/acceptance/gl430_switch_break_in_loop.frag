// exercises: #version 430 core control flow corner cases: break inside a switch inside a for loop (leaves only the switch), continue just before the switch, a do-while whose continue jumps to the condition, a while with a compound condition, a for header declaring two loop variables with a comma increment
#version 430 core
layout(binding = 0) uniform sampler2D baseMap;
uniform int mode;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    float acc = 0.0;
    for (int i = 0; i < 6; ++i) {
        if ((i + mode) % 3 == 0)
            continue;              // next iteration of the for loop
        switch ((i + mode) % 3) {
        case 1:
            acc += 0.1;
            break;                 // leaves the switch only
        default:
            acc += 0.05;
            break;
        }
        acc += 0.01;
    }
    int k = 0;
    float d = 0.0;
    do {
        k++;
        if (k == 2)
            continue;              // goes to the condition
        d += 0.1;
    } while (k < 4);               // d = 0.3
    int w = 0;
    float e = 0.0;
    while (w < 10 && e < 0.35) {
        e += 0.1;
        w++;
    }
    float f = 0.0;
    for (int a = 0, b = 5; a < b; a++, b--)
        f += 0.05;                 // three iterations
    vec3 base = texture(baseMap, vUv).rgb;
    FragColor = vec4(base * 0.6 + vec3(acc, d + e * 0.5, f) * 0.5, 1.0);
}
