// exercises: #version 430 core texture lookup variants: textureOffset, textureLodOffset, texelFetch, texelFetchOffset, textureProj (vec3 and vec4), textureProjOffset, textureProjLod, textureProjLodOffset, textureGrad, textureGradOffset, textureProjGrad, textureProjGradOffset, all with constant offsets
#version 430 core
layout(binding = 0) uniform sampler2D sceneMap;

in vec2 vUv;
in vec4 vProj;
out vec4 FragColor;

void main()
{
    vec2 dx = vec2(1.0 / 64.0, 0.0);
    vec2 dy = vec2(0.0, 1.0 / 64.0);
    vec3 proj3 = vec3(vUv * 1.5, 1.5);
    vec4 proj4 = vec4(vUv * 2.0, 0.0, 2.0);
    ivec2 texel = ivec2(vUv * 63.0);

    vec3 a = textureOffset(sceneMap, vUv, ivec2(1, 0)).rgb;
    vec3 b = textureLodOffset(sceneMap, vUv, 1.0, ivec2(0, -1)).rgb;
    vec3 c = texelFetch(sceneMap, texel, 0).rgb;
    vec3 d = texelFetchOffset(sceneMap, texel, 0, ivec2(-1, 1)).rgb;
    vec3 e = textureProj(sceneMap, proj3).rgb + textureProj(sceneMap, proj4).rgb;
    vec3 f = textureProjOffset(sceneMap, proj3, ivec2(2, 2)).rgb;
    vec3 g = textureProjLod(sceneMap, proj4, 0.5).rgb + textureProjLodOffset(sceneMap, proj3, 0.0, ivec2(-2, 0)).rgb;
    vec3 h = textureGrad(sceneMap, vUv, dx, dy).rgb + textureGradOffset(sceneMap, vUv, dx * 2.0, dy, ivec2(0, 3)).rgb;
    vec3 k = textureProjGrad(sceneMap, proj3, dx, dy).rgb + textureProjGradOffset(sceneMap, proj4, dx, dy * 2.0, ivec2(1, 1)).rgb;
    vec3 sum = (a + b + c + d + f) * 0.1 + (e + g + h + k) * 0.0625;
    FragColor = vec4(sum + vProj.xyz * 0.05, 1.0);
}
