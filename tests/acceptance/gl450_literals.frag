// exercises: #version 450 core literals of every form: decimal, octal (017) and hexadecimal (0x1F, 0XaB) int literals, u/U suffixed uints (3u, 0x10u, 010U), float literals 1.0, .5, 5., 1e-1, 2.5E+1, 3E0, the f/F suffixes (1.5f, 2.0F), true/false, -0.0
#version 450 core
uniform sampler2D baseMap;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    int dec = 17;
    int oct = 017;          // 15
    int hex = 0x1F;         // 31
    int hex2 = 0XaB;        // 171
    uint u1 = 3u;
    uint u2 = 0x10u;        // 16
    uint u3 = 010U;         // 8
    float f1 = .5;
    float f2 = 5.;
    float f3 = 1e-1;
    float f4 = 2.5E+1;
    float f5 = 3E0;
    float f6 = 1.5f;
    float f7 = 2.0F;
    float z = -0.0;
    bool yes = true;
    bool no = false;

    vec3 base = texture(baseMap, vUv).rgb;
    float ints = float(dec + oct + hex + hex2) / 234.0;         // 1
    float uints = float(u1 + u2 + u3) / 27.0;                   // 1
    float floats = (f1 * f2 + f3 * f4 + f5 - f6 * f7) / 4.0;    // (2.5 + 2.5 + 3 - 3) / 4
    vec3 c = base * ints * uints * floats * 0.8 + vec3(yes ? 0.1 : 0.0, no ? 0.5 : 0.0, z + 0.1);
    FragColor = vec4(c, 1.0);
}
