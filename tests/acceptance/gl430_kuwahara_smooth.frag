// exercises: #version 430 core a smoothed Kuwahara (painterly) filter: four quadrant means and variances in constant nested loops with texelFetch, quadrants weighted by inverse variance instead of a hard minimum, const ivec2 quadrant origins
#version 430 core
layout(binding = 0) uniform sampler2D image;

in vec2 vUv;
out vec4 FragColor;

const int R = 2;
const ivec2 origins[4] = ivec2[4](ivec2(-R, -R), ivec2(0, -R), ivec2(-R, 0), ivec2(0, 0));

void main()
{
    ivec2 size = textureSize(image, 0);
    ivec2 center = ivec2(vUv * vec2(size));
    vec3 sum = vec3(0.0);
    float wsum = 0.0;
    for (int q = 0; q < 4; ++q) {
        vec3 mean = vec3(0.0);
        vec3 sq = vec3(0.0);
        for (int j = 0; j <= R; ++j) {
            for (int i = 0; i <= R; ++i) {
                ivec2 p = clamp(center + origins[q] + ivec2(i, j), ivec2(0), size - 1);
                vec3 c = texelFetch(image, p, 0).rgb;
                mean += c;
                sq += c * c;
            }
        }
        const float n = float((R + 1) * (R + 1));
        mean /= n;
        vec3 variance = max(sq / n - mean * mean, vec3(0.0));
        float w = 1.0 / (1.0 + 200.0 * dot(variance, vec3(1.0)));
        sum += mean * w;
        wsum += w;
    }
    FragColor = vec4(sum / wsum, 1.0);
}
