// exercises: #version 440 core lookups with an explicit LOD bias and explicit gradients: texture(sampler2D, uv, bias), texture(samplerCube, dir, bias), textureProj(sampler2D, vec3, bias), textureOffset(sampler2D, uv, offset, bias), textureGrad on a samplerCube, textureGradOffset on a sampler2DArray, textureSize of sampler2DShadow and samplerCubeShadow
#version 440 core
layout(binding = 0) uniform sampler2D baseMap;
layout(binding = 1) uniform samplerCube envMap;
layout(binding = 2) uniform sampler2DArray layerMap;
layout(binding = 3) uniform sampler2DShadow shadowMap;
layout(binding = 4) uniform samplerCubeShadow cubeShadow;
uniform float bias;

in vec2 vUv;
in vec3 vDir;
out vec4 FragColor;

void main()
{
    vec3 dir = normalize(vDir - 0.5 + vec3(0.0, 0.0, 0.8));
    vec3 a = texture(baseMap, vUv, bias).rgb;
    vec3 b = texture(envMap, dir, bias * 2.0).rgb;
    vec3 c = textureProj(baseMap, vec3(vUv * 1.2, 1.2), bias).rgb;
    vec3 d = textureOffset(baseMap, vUv, ivec2(2, 1), bias).rgb;
    vec3 e = textureGrad(envMap, dir, vec3(0.02, 0.0, 0.0), vec3(0.0, 0.02, 0.0)).rgb;
    vec3 f = textureGradOffset(layerMap, vec3(vUv, 1.0), vec2(0.01, 0.0), vec2(0.0, 0.01), ivec2(-1, 2)).rgb;
    float sizes = float(textureSize(shadowMap, 0).x + textureSize(cubeShadow, 0).x) / 128.0;
    vec3 color = (a + c + d) * 0.2 + (b + e) * 0.1 + f * 0.1 + sizes * 0.05;
    FragColor = vec4(color, 1.0);
}
