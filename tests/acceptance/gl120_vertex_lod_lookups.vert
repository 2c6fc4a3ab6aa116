// exercises: GLSL 1.20 vertex-stage explicit-LOD lookups: texture2DLod, texture2DProjLod (vec3 and vec4 forms) and textureCubeLod (core in 1.10/1.20 vertex shaders; the #extension line is what glslang asks for)
#version 120
#extension GL_ARB_shader_texture_lod : require

uniform sampler2D heightMap;
uniform samplerCube skyMap;
uniform mat4 modelViewProjection;

attribute vec3 position;
attribute vec3 normal;
attribute vec2 texcoord;

varying vec3 vColor;

void main()
{
    float h = texture2DLod(heightMap, texcoord, 0.0).r;
    vec3 p3 = texture2DProjLod(heightMap, vec3(texcoord * 2.0, 2.0), 1.0).rgb;
    vec3 p4 = texture2DProjLod(heightMap, vec4(texcoord, 0.0, 1.0), 0.0).rgb;
    vec3 sky = textureCubeLod(skyMap, normal + vec3(position.xy, 0.0), 0.0).rgb;
    vColor = 0.4 * sky + 0.3 * p3 + 0.3 * p4;
    gl_Position = modelViewProjection * vec4(position + normal * h * 0.1, 1.0);
}
