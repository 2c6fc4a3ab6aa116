// exercises: #version 410 core array inputs (in vec3 vLightDirs[2], in float vFalloff[2]) at the vertex stage's locations, indexed in a constant loop, two diffuse lights over a texture
#version 410 core
layout(location = 0) in vec2 vUv;
layout(location = 1) in vec3 vLightDirs[2];
layout(location = 3) in float vFalloff[2];
layout(location = 0) out vec4 FragColor;

uniform sampler2D baseMap;

void main()
{
    vec3 n = vec3(0.0, 0.0, 1.0);
    float light = 0.2;
    for (int i = 0; i < 2; ++i)
        light += max(dot(n, normalize(vLightDirs[i])), 0.0) * vFalloff[i];
    FragColor = vec4(texture(baseMap, vUv).rgb * light, 1.0);
}
