// exercises: vertex texture fetch with texture2DLod in a #version 120 vertex shader, no #extension (core since GLSL 1.10, spec section 8.7)
// REJECTED by glslangValidator 12.0.0: "'texture2DLod' : required extension not requested: GL_ARB_shader_texture_lod"; glslang wrongly gates the vertex-stage Lod built-ins of 1.10/1.20 behind that (fragment-stage) extension. Accepted copy with the #extension line: ../gl120_heightmap_terrain.vert
#version 120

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
