// exercises: GLSL 1.10 for loops with continue (skipping odd iterations) and break (leaving at a data-dependent point), while loop with a break on a computed condition, a loop whose body is a single statement without braces, loop counters of type float, empty for-loop clauses for(;;) ended by break
#version 110

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec4 texel = texture2D(tex, uv);
    float even = 0.0;
    for (int i = 0; i < 10; i++) {
        if (i - (i / 2) * 2 == 1)
            continue;
        even += 0.02;
    }
    float steps = 0.0;
    for (int i = 0; i < 16; i++) {
        if (float(i) / 16.0 > uv.x)
            break;
        steps += 1.0;
    }
    float w = 1.0;
    float k = 0.0;
    while (true) {
        w *= 0.8;
        k += 1.0;
        if (w < uv.y)
            break;
    }
    float f = 0.0;
    for (float x = 0.0; x < 1.0; x += 0.25)
        f += x;                  // 0 + 0.25 + 0.5 + 0.75
    int n = 0;
    for (;;) {
        n++;
        if (n >= 3)
            break;
    }
    vec3 col = texel.rgb * 0.4 + vec3(steps / 16.0 * 0.5, k / 14.0 * 0.5, even + f * 0.1 + float(n) * 0.02);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
