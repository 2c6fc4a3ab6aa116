// exercises: #version 440 core LearnOpenGL bloom two-pass Gaussian blur: const float weight[5] array, uniform bool horizontal selecting the axis, 1.0 / textureSize texel offsets in a constant loop (uniform control flow), brightness extraction with dot() and smoothstep
#version 440 core
layout(binding = 0) uniform sampler2D image;
uniform bool horizontal;

in vec2 TexCoords;
out vec4 FragColor;

const float weight[5] = float[](0.227027, 0.1945946, 0.1216216, 0.054054, 0.016216);

void main()
{
    vec2 texOffset = 1.0 / vec2(textureSize(image, 0));
    vec2 axis = horizontal ? vec2(texOffset.x, 0.0) : vec2(0.0, texOffset.y);
    vec3 result = texture(image, TexCoords).rgb * weight[0];
    for (int i = 1; i < 5; ++i) {
        result += texture(image, TexCoords + axis * float(i)).rgb * weight[i];
        result += texture(image, TexCoords - axis * float(i)).rgb * weight[i];
    }
    float brightness = dot(result, vec3(0.2126, 0.7152, 0.0722));
    vec3 bloom = result * smoothstep(0.3, 0.9, brightness);
    FragColor = vec4(result * 0.7 + bloom * 0.3, 1.0);
}
