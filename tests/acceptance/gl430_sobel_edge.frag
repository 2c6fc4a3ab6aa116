// exercises: #version 430 core Sobel edge detection with texelFetch on a 3x3 neighbourhood clamped to textureSize, const mat3 kernels indexed [column][row], luminance via dot(), edge magnitude with length(vec2), layout(binding) and layout(location)
#version 430 core
layout(binding = 0) uniform sampler2D screenTexture;
uniform vec3 edgeColor;

layout(location = 0) in vec2 TexCoords;
layout(location = 0) out vec4 FragColor;

const mat3 sobelX = mat3(-1.0, -2.0, -1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 1.0);
const mat3 sobelY = mat3(-1.0, 0.0, 1.0, -2.0, 0.0, 2.0, -1.0, 0.0, 1.0);

float luma(ivec2 p, ivec2 size)
{
    return dot(texelFetch(screenTexture, clamp(p, ivec2(0), size - 1), 0).rgb, vec3(0.299, 0.587, 0.114));
}

void main()
{
    ivec2 size = textureSize(screenTexture, 0);
    ivec2 center = ivec2(TexCoords * vec2(size));
    vec2 g = vec2(0.0);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            float l = luma(center + ivec2(i - 1, j - 1), size);
            g += vec2(sobelX[i][j], sobelY[i][j]) * l;
        }
    }
    float edge = smoothstep(0.1, 0.6, length(g));
    vec3 base = texelFetch(screenTexture, center, 0).rgb;
    FragColor = vec4(mix(base, edgeColor, edge), 1.0);
}
