// exercises: GLSL 1.20 do-while loops: the body runs once even when the condition is false at the start, continue inside do-while jumps to the condition, break out of do-while, a do-while with a single non-braced statement, nested do-while in a for
#version 120

uniform float decay;
varying vec2 uv;

void main()
{
    int once = 0;
    do {
        once++;
    } while (false);

    float v = uv.x;
    int iters = 0;
    do {
        v = v * 0.5 + 0.1;
        iters++;
        if (iters > 20)
            break;
    } while (abs(v - 0.2) > 0.01);

    float odd = 0.0;
    int j = 0;
    do {
        j++;
        if (j == 2 || j == 4)
            continue;           // straight to the condition
        odd += 0.1;
    } while (j < 5);

    float grid = 0.0;
    for (int a = 0; a < 3; a++) {
        int b = 0;
        do
            b++;
        while (b < a);
        grid += float(b) * uv.y * 0.1;
    }
    float k = decay;
    do k *= 0.9; while (k > uv.y);

    vec3 col = vec3(float(once) * 0.2 + float(iters) / 8.0 * 0.5, odd + grid, k * 0.8);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
