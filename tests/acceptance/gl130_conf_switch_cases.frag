// exercises: GLSL 1.30 switch on an int without fall-through between non-empty cases: several labels sharing one body, default placed in the middle, negative case labels, a case ending in return-free break inside braces, switch on a uint with u labels, a nested switch on a uniform, the last case ending without break
#version 130

uniform int variant;
in vec2 uv;
out vec4 fragColor;

void main()
{
    int band = int(uv.x * 6.0) - 2;           // -2..3
    vec3 c = vec3(0.1);
    switch (band) {
    case -2:
    case -1:
        c.r += 0.4;
        break;
    default:
        c.b += 0.5;
        break;
    case 0:
    case 1:
        c.g += 0.5;
        break;
    case 2: {
        c.b += 0.3;
        c.r += 0.1;
        break;
    }
    }
    uint row = uint(uv.y * 3.0);
    switch (row) {
    case 0u:
        switch (variant) {
        case 1: c *= 0.8; break;
        case 2: c *= 0.9; break;
        default: c *= 1.0; break;
        }
        break;
    case 1u:
        c += vec3(0.1, 0.1, 0.0);
        break;
    case 2u:
        c += vec3(0.0, 0.15, 0.15);
    }
    fragColor = vec4(clamp(c + 0.2 * vec3(uv, 0.0), 0.0, 1.0), 1.0);
}
