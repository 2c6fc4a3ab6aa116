// exercises: ES 1.00 vertex texture fetch with texture2DLod and texture2D (the vertex stage reads the base level), height map terrain with normals from neighbour taps, attribute/varying, highp precision
#version 100
precision highp float;

uniform sampler2D u_heightMap;
uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform float u_heightScale;
uniform float u_texel;

attribute vec2 a_grid; // 0..1

varying vec2 v_uv;
varying vec3 v_normal;
varying float v_height;

void main()
{
    float h = texture2DLod(u_heightMap, a_grid, 0.0).r;
    float hx = texture2D(u_heightMap, a_grid + vec2(u_texel, 0.0)).r;
    float hy = texture2D(u_heightMap, a_grid + vec2(0.0, u_texel)).r;
    v_normal = normalize(vec3((h - hx) * u_heightScale, u_texel, (h - hy) * u_heightScale));
    v_uv = a_grid;
    v_height = h;
    vec4 p = vec4(a_grid.x - 0.5, h * u_heightScale, a_grid.y - 0.5, 1.0);
    gl_Position = u_projection * u_modelView * p;
}
