// exercises: GLSL 3.30 vertex-stage texture() and textureOffset-free neighbour taps on a height map (terrain displacement and normals), layout(location) inputs, texture-read splat weights passed on
#version 330 core
layout(location = 0) in vec2 aGrid;  // 0..1

uniform sampler2D heightMap;
uniform sampler2D splatMap;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 terrainScale; // x/z extent, y height

out vec3 vWorldPos;
out vec3 vNormal;
out vec2 vUv;
out vec4 vSplat;

float heightAt(vec2 uv)
{
    return texture(heightMap, uv).r * terrainScale.y;
}

void main()
{
    vec2 texel = 1.0 / vec2(textureSize(heightMap, 0));
    float h = heightAt(aGrid);
    float dx = heightAt(aGrid + vec2(texel.x, 0.0)) - heightAt(aGrid - vec2(texel.x, 0.0));
    float dz = heightAt(aGrid + vec2(0.0, texel.y)) - heightAt(aGrid - vec2(0.0, texel.y));
    vec3 n = normalize(vec3(-dx / (2.0 * texel.x * terrainScale.x), 1.0, -dz / (2.0 * texel.y * terrainScale.z)));

    vec4 world = model * vec4((aGrid.x - 0.5) * terrainScale.x, h, (aGrid.y - 0.5) * terrainScale.z, 1.0);
    vWorldPos = world.xyz;
    vNormal = mat3(model) * n;
    vUv = aGrid;
    vSplat = texture(splatMap, aGrid);
    gl_Position = projection * view * world;
}
