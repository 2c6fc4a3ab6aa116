// exercises: #version 430 core sampler2DArray: texture(sampler2DArray, vec3(uv, layer)), textureLod and textureOffset on an array, texelFetch with an ivec3, textureSize returning ivec3 (the layer count in z), a smooth blend between two layers
#version 430 core
layout(binding = 0) uniform sampler2DArray terrainLayers;
uniform float layerBlend;

in vec2 vUv;
in vec3 vNormal;
out vec4 FragColor;

void main()
{
    ivec3 size = textureSize(terrainLayers, 0);
    float layers = float(size.z);
    vec3 grass = texture(terrainLayers, vec3(vUv, 0.0)).rgb;
    vec3 rock = textureLod(terrainLayers, vec3(vUv * 2.0, 1.0), 0.0).rgb;
    vec3 shifted = textureOffset(terrainLayers, vec3(vUv, 1.0), ivec2(2, -1)).rgb;
    ivec3 texel = ivec3(ivec2(vUv * vec2(size.xy - 1)), 1);
    vec3 fetched = texelFetch(terrainLayers, texel, 0).rgb;
    float slope = smoothstep(0.3, 0.7, vNormal.y + layerBlend * 0.2);
    vec3 c = mix(grass, rock, slope) * 0.8 + (shifted + fetched) * 0.1;
    FragColor = vec4(c * (layers / 2.0), 1.0);
}
