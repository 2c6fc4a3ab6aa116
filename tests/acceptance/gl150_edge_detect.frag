// exercises: Sobel edge-detection post-process, 3x3 kernel with nested loops, texelFetch on ivec2 coords, luminance dot
#version 150

uniform sampler2D screenTexture;
uniform float edgeThreshold;

in vec2 uv;

out vec4 fragColor;

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

void main()
{
    ivec2 size = textureSize(screenTexture, 0);
    ivec2 p = ivec2(uv * vec2(size));
    float gx = 0.0;
    float gy = 0.0;
    for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
            ivec2 q = clamp(p + ivec2(x, y), ivec2(0), size - 1);
            float l = luma(texelFetch(screenTexture, q, 0).rgb);
            float wx = float(x) * (y == 0 ? 2.0 : 1.0);
            float wy = float(y) * (x == 0 ? 2.0 : 1.0);
            gx += l * wx;
            gy += l * wy;
        }
    }
    float g = length(vec2(gx, gy));
    vec3 base = texture(screenTexture, uv).rgb;
    fragColor = vec4(g > edgeThreshold ? vec3(0.0) : base, 1.0);
}
