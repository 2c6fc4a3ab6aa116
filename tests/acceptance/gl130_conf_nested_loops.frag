// exercises: GLSL 1.30 nested loops: an inner break leaving only the inner loop, continue in the inner loop, a flag to leave both loops, an inner bound depending on the outer counter (triangular iteration), while inside for, loop-carried vec accumulation, textureLod kept valid in the varying-dependent loop
#version 130

uniform sampler2D tex;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 acc = vec3(0.0);
    int tri = 0;
    for (int i = 0; i < 5; i++) {
        for (int j = 0; j <= i; j++) {
            if (j == 3)
                continue;
            tri++;
        }
    }
    bool done = false;
    int hitI = -1;
    for (int i = 0; i < 6 && !done; i++) {
        for (int j = 0; j < 6; j++) {
            if (float(i * 6 + j) / 36.0 > uv.x) {
                done = true;
                hitI = i;
                break;
            }
        }
    }
    for (int y = -1; y <= 1; y++) {
        int x = -1;
        while (x <= 1) {
            acc += textureLod(tex, uv + vec2(x, y) * 0.03, 0.0).rgb;
            x++;
        }
    }
    acc /= 9.0;
    vec3 col = acc * 0.6 + vec3(float(tri) / 14.0 * 0.3, float(hitI + 1) / 6.0 * 0.4, 0.1);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
