// exercises: #version 430 core vertex-stage texture reads with textureLod (height displacement) and texelFetch (a splat weight), textureSize in the vertex stage, normals from central differences of the height map, layout(binding) sampler in a vertex shader
#version 430 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

layout(binding = 0) uniform sampler2D heightMap;
uniform mat4 mvp;
uniform float heightScale;

layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec2 vUv;
layout(location = 2) out float vSplat;

void main()
{
    vec2 texel = 1.0 / vec2(textureSize(heightMap, 0));
    float h = textureLod(heightMap, aUv, 0.0).r;
    float hl = textureLod(heightMap, aUv - vec2(texel.x, 0.0), 0.0).r;
    float hr = textureLod(heightMap, aUv + vec2(texel.x, 0.0), 0.0).r;
    float hd = textureLod(heightMap, aUv - vec2(0.0, texel.y), 0.0).r;
    float hu = textureLod(heightMap, aUv + vec2(0.0, texel.y), 0.0).r;
    vNormal = normalize(vec3(hl - hr, hd - hu, 2.0 * texel.x * 8.0));
    vSplat = texelFetch(heightMap, ivec2(aUv * 63.0), 0).g;
    vUv = aUv;
    gl_Position = mvp * vec4(aPos.xy, aPos.z + h * heightScale * 0.2, 1.0);
}
