// exercises: GLSL 1.10 vertex-stage lookups with explicit LOD (core in 1.10 vertex shaders; the #extension is for glslang): texture2DLod, texture2DProjLod with vec3 and vec4 coordinates, textureCubeLod, displacement along the normal, attribute/varying
#version 110
#extension GL_ARB_shader_texture_lod : enable

uniform sampler2D heightMap;
uniform samplerCube env;
uniform mat4 modelViewProjection;

attribute vec3 position;
attribute vec3 normal;
attribute vec2 texcoord;

varying vec3 tint;
varying vec2 uv;

void main()
{
    float h = texture2DLod(heightMap, texcoord, 0.0).r;
    vec4 p1 = texture2DProjLod(heightMap, vec3(texcoord, 1.0), 1.0);
    vec4 p2 = texture2DProjLod(heightMap, vec4(texcoord * 0.5, 0.0, 0.5), 0.0);
    vec4 c = textureCubeLod(env, normalize(vec3(texcoord - 0.5, 1.0)), 0.0);
    tint = c.rgb * 0.5 + vec3(p1.g, p2.b, h) * 0.5;
    uv = texcoord;
    vec3 displaced = position + normal * h * 0.1;
    gl_Position = modelViewProjection * vec4(displaced * 0.9, 1.0);
}
