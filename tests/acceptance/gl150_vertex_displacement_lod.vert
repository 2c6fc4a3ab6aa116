// exercises: GLSL 1.50 vertex texture fetch: textureLod and textureLodOffset in the vertex stage for a height map, a central-difference normal from offset taps, displacement along the normal, textureSize in the vertex stage
#version 150

uniform sampler2D heightMap;
uniform mat4 modelViewProjection;
uniform float amplitude;

in vec3 position;
in vec2 texcoord;

out vec3 displacedNormal;
out float height;

void main()
{
    float h = textureLod(heightMap, texcoord, 0.0).r;
    float hx = textureLodOffset(heightMap, texcoord, 0.0, ivec2(1, 0)).r
             - textureLodOffset(heightMap, texcoord, 0.0, ivec2(-1, 0)).r;
    float hy = textureLodOffset(heightMap, texcoord, 0.0, ivec2(0, 1)).r
             - textureLodOffset(heightMap, texcoord, 0.0, ivec2(0, -1)).r;
    float texel = 1.0 / float(textureSize(heightMap, 0).x);
    displacedNormal = normalize(vec3(-hx, -hy, 2.0 * texel * 8.0));
    height = h;
    vec3 p = position + vec3(0.0, 0.0, h * amplitude * 0.3);
    gl_Position = modelViewProjection * vec4(p, 1.0);
}
