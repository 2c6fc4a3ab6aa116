// exercises: GLSL 1.30 switch inside a for loop: break inside a case leaves only the switch (the loop goes on), a flag set in a case skipping the code after the switch, a return-free early loop exit by a flag set in a case, a loop inside a case
#version 130

uniform int mode;
in vec2 uv;
out vec4 fragColor;

void main()
{
    float afterSwitch = 0.0;
    float inCase = 0.0;
    float inner = 0.0;
    bool stop = false;
    bool skip = false;
    for (int i = 0; i < 6 && !stop; i++) {
        switch (i) {
        case 1:
            inCase += 0.1;
            break;                 // leaves the switch only
        case 2:
            inCase += 0.2;
            skip = true;           // afterSwitch not incremented this time
            break;
        case 4:
            for (int j = 0; j < 3; j++)
                inner += uv.x * 0.1;
            break;
        case 5:
            stop = uv.y > 0.5;
            break;
        default:
            break;
        }
        if (!skip)
            afterSwitch += 0.1;    // runs for i = 0, 1, 3, 4, 5
        skip = false;
    }
    int picked = 0;
    for (int k = 0; k < 4; k++) {
        switch (mode) {
        case 1: picked += 1; break;
        case 2: picked += 2; break;
        default: picked += 3; break;
        }
    }
    vec3 col = vec3(afterSwitch, inCase * 2.0, inner * 2.0) + vec3(uv * 0.3, float(picked) / 12.0 * 0.3);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
