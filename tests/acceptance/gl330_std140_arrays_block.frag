// exercises: #version 330 core std140 array strides in a uniform block without an instance name: float weights[4] and vec2 offsets[3] (each element padded to 16 bytes), then a vec3 and a float packed into one slot, a trailing vec4; a weighted blur reading them
#version 330 core
layout(std140) uniform BlurParams {
    float weights[4];
    vec2 offsets[3];
    vec3 tint;
    float gain;
    vec4 extra;
};

uniform sampler2D image;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec3 sum = texture(image, vUv).rgb * (weights[0] + 0.1);
    float wsum = weights[0] + 0.1;
    for (int i = 0; i < 3; ++i) {
        vec2 o = (offsets[i] - 0.5) * 0.05;
        sum += texture(image, vUv + o).rgb * weights[i + 1];
        wsum += weights[i + 1];
    }
    vec3 c = sum / wsum;
    FragColor = vec4(c * (0.5 + tint * 0.5) * (0.6 + gain * 0.4) + extra.rgb * 0.1, 1.0);
}
