// exercises: GLSL 1.40 texture() with implicit LOD in the vertex stage (the base level: there are no derivatives there), texture() on a samplerCube in the vertex stage, textureProj in the vertex stage, displacement and a per-vertex environment colour
#version 140

uniform sampler2D heightMap;
uniform samplerCube irradiance;
uniform mat4 modelViewProjection;

in vec3 position;
in vec3 normal;
in vec2 texcoord;

out vec3 vertexLight;
out vec2 uv;

void main()
{
    float h = texture(heightMap, texcoord).g;
    vec3 env = texture(irradiance, normalize(normal + vec3(position.xy, 0.0))).rgb;
    vec3 proj = textureProj(heightMap, vec3(texcoord * 0.8, 0.8)).rgb;
    vertexLight = env * 0.7 + proj * 0.3;
    uv = texcoord;
    gl_Position = modelViewProjection * vec4(position + normal * h * 0.15, 1.0);
}
