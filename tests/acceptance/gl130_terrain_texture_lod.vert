// exercises: GLSL 1.30 vertex-stage textureLod and texture() on a height map (terrain), textureSize in the vertex stage for the texel step, in/out, uniform mat4 mvp
#version 130

uniform sampler2D heightMap;
uniform sampler2D colorRamp;
uniform mat4 mvp;
uniform float heightScale;

in vec2 gridPos; // 0..1

out vec2 texCoord;
out vec3 normal;
out vec3 tint;

void main()
{
    vec2 texel = 1.0 / vec2(textureSize(heightMap, 0));
    float h = textureLod(heightMap, gridPos, 0.0).r;
    float hx = textureLod(heightMap, gridPos + vec2(texel.x, 0.0), 0.0).r;
    float hz = textureLod(heightMap, gridPos + vec2(0.0, texel.y), 0.0).r;
    normal = normalize(vec3((h - hx) * heightScale, texel.x * 2.0, (h - hz) * heightScale));
    tint = texture(colorRamp, vec2(h, 0.5)).rgb;
    texCoord = gridPos;
    gl_Position = mvp * vec4(gridPos.x * 2.0 - 1.0, h * heightScale, gridPos.y * 2.0 - 1.0, 1.0);
}
