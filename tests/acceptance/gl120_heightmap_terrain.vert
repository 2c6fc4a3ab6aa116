// exercises: vertex texture fetch with texture2DLod (vertex stage only), #extension directive, uniform float scale, displacement
#version 120
// texture2DLod is core in 1.20 vertex shaders; glslang nevertheless wants the extension (see rejected/).
#extension GL_ARB_shader_texture_lod : enable

uniform sampler2D heightMap;
uniform mat4 modelViewProjection;
uniform float heightScale;
uniform vec2 terrainSize;

attribute vec2 gridPos; // 0..1 across the terrain

varying vec2 uv;
varying float height;

void main()
{
    uv = gridPos;
    height = texture2DLod(heightMap, gridPos, 0.0).r;
    vec3 pos = vec3((gridPos.x - 0.5) * terrainSize.x,
                    height * heightScale,
                    (gridPos.y - 0.5) * terrainSize.y);
    gl_Position = modelViewProjection * vec4(pos, 1.0);
}
