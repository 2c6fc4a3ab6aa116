// exercises: GLSL 1.50 Kuwahara painterly filter: four quadrant means and variances over constant loop bounds with texelFetch, the minimum-variance quadrant chosen with a running comparison, ivec2 arithmetic
#version 150

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 size = textureSize(image, 0);
    ivec2 p = ivec2(uv * vec2(size));
    const int R = 2;
    ivec2 corners[4] = ivec2[4](ivec2(-R, -R), ivec2(0, -R), ivec2(-R, 0), ivec2(0, 0));
    vec3 best = vec3(0.0);
    float bestVar = 1e9;
    for (int q = 0; q < 4; q++) {
        vec3 sum = vec3(0.0), sq = vec3(0.0);
        for (int j = 0; j <= R; j++) {
            for (int i = 0; i <= R; i++) {
                vec3 c = texelFetch(image, clamp(p + corners[q] + ivec2(i, j), ivec2(0), size - 1), 0).rgb;
                sum += c;
                sq += c * c;
            }
        }
        float n = float((R + 1) * (R + 1));
        vec3 mean = sum / n;
        vec3 var = sq / n - mean * mean;
        float v = var.r + var.g + var.b;
        if (v < bestVar) {
            bestVar = v;
            best = mean;
        }
    }
    fragColor = vec4(best, 1.0);
}
