// exercises: #version 420 core loose uniform arrays (uniform float weights[5], uniform vec2 taps[5]) read element by element in a constant loop, a separable-blur style weighted sum normalised by the weight total, 1 / textureSize texel steps
#version 420 core
layout(binding = 0) uniform sampler2D image;
uniform float weights[5];
uniform vec2 taps[5];

in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec2 texel = 1.0 / vec2(textureSize(image, 0));
    vec3 sum = vec3(0.0);
    float total = 0.0;
    for (int i = 0; i < 5; ++i) {
        vec2 o = (taps[i] - 0.5) * 4.0 * texel;
        sum += texture(image, vUv + o).rgb * weights[i];
        total += weights[i];
    }
    FragColor = vec4(sum / total, 1.0);
}
