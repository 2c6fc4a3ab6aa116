// exercises: #version 410 core vertex-stage textureLod on a height map with layout(location) in/out (separate-shader-object style), instanced terrain tiles offset by gl_InstanceID, fog distance out
#version 410 core
layout(location = 0) in vec2 aLocal;  // 0..1 inside a tile

layout(location = 0) out vec2 vUv;
layout(location = 1) out float vHeight;
layout(location = 2) out float vFogDepth;

uniform sampler2D heightMap;
uniform mat4 viewProjection;
uniform mat4 view;
uniform int tilesPerRow;
uniform float tileSize;
uniform float heightScale;

void main()
{
    vec2 tile = vec2(gl_InstanceID % tilesPerRow, gl_InstanceID / tilesPerRow);
    vec2 uv = (tile + aLocal) / float(tilesPerRow);
    float h = textureLod(heightMap, uv, 0.0).r;
    vec4 world = vec4((tile + aLocal).x * tileSize, h * heightScale, (tile + aLocal).y * tileSize, 1.0);
    vUv = uv;
    vHeight = h;
    vFogDepth = -(view * world).z;
    gl_Position = viewProjection * world;
}
