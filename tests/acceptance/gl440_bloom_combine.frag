// exercises: #version 440 core the LearnOpenGL bloom final pass: additive scene + blurred bloom, exposure tone mapping with exp(), gamma, a uniform bool toggle, layout(binding) on two samplers
#version 440 core
layout(binding = 0) uniform sampler2D scene;
layout(binding = 1) uniform sampler2D bloomBlur;
uniform bool bloom;
uniform float exposure;

layout(location = 0) in vec2 TexCoords;
layout(location = 0) out vec4 FragColor;

void main()
{
    const float gamma = 2.2;
    vec3 hdrColor = texture(scene, TexCoords).rgb;
    vec3 bloomColor = texture(bloomBlur, TexCoords * 0.5 + 0.25).rgb;
    if (bloom)
        hdrColor += bloomColor * 0.8;
    vec3 result = vec3(1.0) - exp(-hdrColor * (exposure + 0.5));
    result = pow(result, vec3(1.0 / gamma));
    FragColor = vec4(result, 1.0);
}
