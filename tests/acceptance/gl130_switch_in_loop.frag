// exercises: GLSL 1.30 control flow mixing loops and switch: `continue` inside a switch inside a for loop, `break` of an inner while loop inside a case, negative case labels, a switch holding only a default, a declaration at case level without braces
#version 130

uniform int mode;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 c = vec3(0.05);
    int cell = int(uv.x * 4.0) - 2;            // -2..1
    for (int i = 0; i < 6; i++) {
        switch (i % 3) {
        case 0:
            if (i == 3)
                continue;                       // next loop iteration
            c.r += 0.1;
            break;
        case 1: {
            int n = 0;
            while (true) {
                n++;
                if (n >= i)
                    break;                      // leaves the while only
            }
            c.g += 0.05 * float(n);
            break;
        }
        default:
            c.b += 0.08;
            break;
        }
    }
    switch (cell) {
    case -2:
        float w = 0.2;
        c += w;
        break;
    case -1: c *= 0.8; break;
    case 0: c.rg = c.gr; break;
    default: c = 1.0 - c; break;
    }
    switch (mode) {
    default:
        c *= 0.5 + 0.5 * uv.y;
        break;
    }
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
