// exercises: #version 440 core sampler2DArray lookup variants: textureGrad and textureLodOffset on an array, texelFetch at mip level 1, textureSize at level 1, textureQueryLevels on an array, a layer index rounded from a float
#version 440 core
layout(binding = 0) uniform sampler2DArray layersMap;
uniform float layerPick;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    int levels = textureQueryLevels(layersMap);
    ivec3 size1 = textureSize(layersMap, min(1, levels - 1));
    float layer = floor(layerPick * 1.6 + 0.2);         // 0 or 1, away from the .5 tie
    vec3 g = textureGrad(layersMap, vec3(vUv, layer), vec2(0.02, 0.0), vec2(0.0, 0.02)).rgb;
    vec3 o = textureLodOffset(layersMap, vec3(vUv, 1.0 - layer), 0.0, ivec2(3, -2)).rgb;
    ivec2 p = clamp(ivec2(vUv * vec2(size1.xy)), ivec2(0), size1.xy - 1);
    vec3 f = texelFetch(layersMap, ivec3(p, 0), min(1, levels - 1)).rgb;
    FragColor = vec4(g * 0.5 + o * 0.3 + f * 0.2, 1.0);
}
