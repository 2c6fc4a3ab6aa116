// exercises: ES 1.00 loops within Appendix A limits: for with constant bounds counting up and down, float loop index, nested loops, while and do-while loops with constant trip counts, break and continue, loop-carried accumulation; 5x5 box blur and a radial falloff
#version 100
precision mediump float;

uniform sampler2D u_image;
uniform vec2 u_texel;

varying vec2 v_uv;

void main()
{
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (int y = -2; y <= 2; y++) {
        for (int x = 2; x >= -2; x--) {
            if (x == 0 && y == 0)
                continue;
            float w = 1.0 / (1.0 + float(x * x + y * y));
            sum += texture2D(u_image, v_uv + vec2(float(x), float(y)) * u_texel * 0.02).rgb * w;
            weight += w;
        }
    }
    sum /= weight;

    float rings = 0.0;
    for (float r = 0.1; r < 0.55; r += 0.1) {
        rings += smoothstep(r - 0.05, r, length(v_uv - 0.5)) * 0.1;
        if (rings > 0.35)
            break;
    }

    int n = 0;
    float halving = 1.0;
    while (n < 4) {
        halving *= 0.5 + 0.1 * v_uv.x;
        n++;
    }
    int d = 0;
    float acc = 0.0;
    do {
        acc += v_uv.y * 0.25;
        d++;
    } while (d < 3);

    gl_FragColor = vec4(sum * (0.6 + rings) + vec3(halving, acc, 0.0) * 0.2, 1.0);
}
