// exercises: #version 450 core SSAO blur pass: a 4x4 box blur with texture() taps at 1/textureSize offsets in constant nested loops starting at -2, a single-channel result written as grey, layout(binding) sampler
#version 450 core
layout(binding = 0) uniform sampler2D ssaoInput;

in vec2 TexCoords;
layout(location = 0) out vec4 FragColor;

void main()
{
    vec2 texelSize = 1.0 / vec2(textureSize(ssaoInput, 0));
    float result = 0.0;
    for (int x = -2; x < 2; ++x) {
        for (int y = -2; y < 2; ++y) {
            vec2 offset = vec2(float(x), float(y)) * texelSize;
            result += texture(ssaoInput, TexCoords + offset).r;
        }
    }
    float ao = result / (4.0 * 4.0);
    FragColor = vec4(vec3(ao), 1.0);
}
