// exercises: #version 450 core parallax occlusion mapping: a constant-bound layer loop with an early break reading textureLod (no implicit derivatives in the divergent loop), derivatives taken once before the loop for the LOD, interpolation between the last two layers, a normal map in tangent space
#version 450 core
layout(binding = 0) uniform sampler2D diffuseMap;
layout(binding = 1) uniform sampler2D normalMap;
layout(binding = 2) uniform sampler2D depthMap;
uniform float heightScale;

in vec2 TexCoords;
in vec3 TangentViewPos;
in vec3 TangentFragPos;
in vec3 TangentLightPos;
out vec4 FragColor;

vec2 parallax(vec2 uv, vec3 viewDir, float lod)
{
    const int numLayers = 16;
    float layerDepth = 1.0 / float(numLayers);
    vec2 P = viewDir.xy / (viewDir.z + 0.5) * heightScale * 0.1;
    vec2 deltaUv = P / float(numLayers);
    vec2 cur = uv;
    float curDepth = textureLod(depthMap, cur, lod).r;
    float curLayer = 0.0;
    for (int i = 0; i < numLayers; ++i) {
        if (curLayer >= curDepth)
            break;
        cur -= deltaUv;
        curDepth = textureLod(depthMap, cur, lod).r;
        curLayer += layerDepth;
    }
    vec2 prev = cur + deltaUv;
    float after = curDepth - curLayer;
    float before = textureLod(depthMap, prev, lod).r - curLayer + layerDepth;
    float w = after / (after - before - 0.0001);
    return mix(cur, prev, clamp(w, 0.0, 1.0));
}

void main()
{
    vec2 size = vec2(textureSize(depthMap, 0));
    vec2 dx = dFdx(TexCoords * size);
    vec2 dy = dFdy(TexCoords * size);
    float lod = max(0.5 * log2(max(max(dot(dx, dx), dot(dy, dy)), 1e-8)), 0.0);
    vec3 viewDir = normalize(TangentViewPos - TangentFragPos + vec3(0.0, 0.0, 0.8));
    vec2 uv = parallax(TexCoords, viewDir, lod);
    vec3 normal = normalize(textureLod(normalMap, uv, lod).rgb * 2.0 - 1.0 + vec3(0.0, 0.0, 1.0));
    vec3 color = textureLod(diffuseMap, uv, lod).rgb;
    vec3 lightDir = normalize(TangentLightPos - TangentFragPos + vec3(0.0, 0.0, 0.8));
    float diff = max(dot(lightDir, normal), 0.0);
    FragColor = vec4(color * (0.2 + 0.8 * diff), 1.0);
}
