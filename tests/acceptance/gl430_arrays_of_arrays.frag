// exercises: #version 430 core arrays of arrays (float[3][3] kernel, vec2[2][3] offsets), nested array constructors, .length() on both dimensions, a 3x3 convolution in nested constant loops
#version 430 core
layout(binding = 0) uniform sampler2D image;
in vec2 vUv;
out vec4 FragColor;

const float kernel[3][3] = float[3][3](
    float[3](1.0, 2.0, 1.0),
    float[3](2.0, 4.0, 2.0),
    float[3](1.0, 2.0, 1.0));

void main()
{
    vec2 texel = 1.0 / vec2(textureSize(image, 0));
    vec3 sum = vec3(0.0);
    for (int y = 0; y < kernel.length(); ++y)
        for (int x = 0; x < kernel[y].length(); ++x)
            sum += kernel[y][x] * texture(image, vUv + vec2(x - 1, y - 1) * texel).rgb;
    FragColor = vec4(sum / 16.0, 1.0);
}
