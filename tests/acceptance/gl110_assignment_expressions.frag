// exercises: GLSL 1.10 assignments used as expressions: chained assignment (a = b = c), an assignment inside an if condition, a post-increment in a while condition (re-evaluated every iteration), a pre-decrement in a for condition, for (;;) with a counted break, nested ?: with assignments in the arms
#version 110

varying vec3 color;
varying vec2 uv;

void main()
{
    float a, b, c;
    a = b = c = 0.25;                       // all three 0.25
    b += 0.25;                              // 0.5

    float t;
    vec3 outColor = color * 0.5;
    if ((t = uv.x * 0.5) > 0.0)
        outColor.r += t * 0.2;

    int i = 0;
    float w = 0.0;
    while (i++ < 4)                         // body runs 4 times; i ends at 5
        w += 0.05;

    float u = 0.0;
    for (int k = 5; --k > 0; )              // k = 4, 3, 2, 1
        u += float(k) * 0.01;               // 0.1

    int n = 0;
    for (;;) {
        if (++n >= 3)
            break;
    }

    float sel;
    float s = uv.y > 0.5 ? (sel = 0.3) : (uv.y > 0.25 ? (sel = 0.2) : (sel = 0.1));
    outColor += vec3(a + b, w + u, c) * 0.3 + vec3(float(i + n) * 0.01) + vec3(0.0, 0.0, s + sel) * 0.3;
    gl_FragColor = vec4(clamp(outColor, 0.0, 1.0), 1.0);
}
