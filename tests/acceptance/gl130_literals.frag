// exercises: GLSL 1.30 literals of every form: decimal, octal (017) and hexadecimal (0x1F, 0XaB) ints, uint suffixes u and U, floats with and without a leading or trailing digit (.5, 2.), exponents (1e-1, 2.5E+1, 5E-2), the f and F suffixes, true/false
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    int dec = 12;
    int oct = 017;                 // 15
    int hex = 0x1F;                // 31
    int hex2 = 0XaB;               // 171
    uint u1 = 7u;
    uint u2 = 0x10U;               // 16
    uint u3 = 010u;                // 8
    float f1 = .5;
    float f2 = 2.;
    float f3 = 1e-1;
    float f4 = 2.5E+1;
    float f5 = 5E-2;
    float f6 = 0.75f;
    float f7 = 3.0F;
    bool yes = true, no = false;
    float ints = float(dec + oct + hex) / 58.0;          // 1.0
    float uints = float(u1 + u2 + u3) / 31.0;            // 1.0
    float h2 = float(hex2) / 171.0;                      // 1.0
    vec3 col = vec3(uv * f1 * f2, f3 * f4 * f5 * 0.8);   // uv, 0.1
    col *= vec3(ints, uints, h2) * f6 * (f7 / 3.0);
    if (yes && !no)
        col += 0.1;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
