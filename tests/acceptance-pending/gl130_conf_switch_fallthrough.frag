// exercises: GLSL 1.30 switch on an int: fallthrough from one case into the next, several labels on one body, default placed in the middle, a case without break at the end, negative case labels, switch on a uint with u labels, nested switch, break inside a braced case
// pending: E0218 a `switch` case of the frag stage falls through to the next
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
        c.r += 0.2;                           // falls through
    case -1:
        c.r += 0.2;
        break;
    case 0:
    case 1:
        c.g += 0.5;
        break;
    default:
        c.b += 0.2;                           // falls through into case 2
    case 2: {
        c.b += 0.3;
        break;
    }
    }
    uint row = uint(uv.y * 3.0);
    switch (row) {
    case 0u:
        switch (variant) {
        case 1: c *= 0.8; break;
        case 2: c *= 0.9; break;
        default: c *= 1.0;
        }
        break;
    case 1u:
        c += vec3(0.1, 0.1, 0.0);
        break;
    case 2u:
        c += vec3(0.0, 0.15, 0.15);           // last case, no break
    }
    fragColor = vec4(clamp(c + 0.2 * vec3(uv, 0.0), 0.0, 1.0), 1.0);
}
