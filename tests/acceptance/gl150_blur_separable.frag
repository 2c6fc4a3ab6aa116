// exercises: separable Gaussian blur post-process, textureSize, for loop, const float array, uniform vec2 direction
#version 150

uniform sampler2D image;
uniform vec2 direction; // (1,0) or (0,1)

in vec2 uv;

out vec4 fragColor;

const float weight[5] = float[](0.227027, 0.1945946, 0.1216216, 0.054054, 0.016216);

void main()
{
    vec2 texel = 1.0 / vec2(textureSize(image, 0));
    vec3 result = texture(image, uv).rgb * weight[0];
    for (int i = 1; i < 5; ++i) {
        vec2 off = direction * texel * float(i);
        result += texture(image, uv + off).rgb * weight[i];
        result += texture(image, uv - off).rgb * weight[i];
    }
    fragColor = vec4(result, 1.0);
}
