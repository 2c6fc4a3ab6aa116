// exercises: GLSL 1.30 switch on an int computed from a varying without fall-through: several labels sharing one body, default placed in the middle, a nested switch inside a braced case, return-free breaks in every case, switch on a uint with uint labels
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    int band = int(uv.x * 6.0);                     // 0..5
    uint row = uint(uv.y * 3.0);                    // 0..2
    vec3 c = vec3(0.1);
    switch (band) {
    case 0:
        c.r += 0.3;
        c.g += 0.3;
        break;
    case 1:
        c.g += 0.3;
        break;
    default:
        c = vec3(0.5, 0.5, 0.5);
        break;
    case 2:
    case 3: {
        float k = float(band) * 0.1;
        c.b += 0.4 + k;
        switch (band) {
        case 2: c.r += 0.2; break;
        case 3: c.g += 0.2; break;
        }
        break;
    }
    case 5:
        c = vec3(0.8, 0.2, 0.6);
        break;
    }
    switch (row) {
    case 0u: c *= 0.7; break;
    case 1u: c *= 0.9; break;
    default: c = c * 0.8 + 0.2; break;
    }
    fragColor = vec4(c, 1.0);
}
