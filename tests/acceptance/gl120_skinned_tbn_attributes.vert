// exercises: GLSL 1.20 a skinned, normal-mapped mesh's full vertex layout: nine float attributes (position, normal, tangent, bitangent, two texture coordinate sets, colour, bone weights and float bone indices), within GL's minimum of 16 vertex attributes, a uniform mat4 bone palette indexed by int(indices)
#version 120

uniform mat4 mvp;
uniform mat4 bones[4];

attribute vec3 position;
attribute vec3 normal;
attribute vec3 tangent;
attribute vec3 bitangent;
attribute vec2 texcoord;
attribute vec2 texcoord2;
attribute vec4 color;
attribute vec4 boneWeights;
attribute vec4 boneIndices;

varying vec3 vTangentLight;
varying vec2 vUv;
varying vec2 vLightmapUv;
varying vec4 vColor;

void main()
{
    vec4 w = abs(boneWeights) + 0.25;
    w /= dot(w, vec4(1.0));                          // weights that sum to one
    ivec4 idx = ivec4(clamp(boneIndices * 3.0, 0.0, 3.0));
    mat4 skin = bones[idx.x] * w.x + bones[idx.y] * w.y + bones[idx.z] * w.z + bones[idx.w] * w.w;
    vec3 p = (skin * vec4(position, 1.0)).xyz;
    mat3 tbn = mat3(normalize(tangent), normalize(bitangent + vec3(0.0, 0.001, 0.0)), normalize(normal));
    vTangentLight = (transpose(tbn) * normalize(vec3(0.3, 0.5, 1.0))) * 0.5 + 0.5;
    vUv = texcoord;
    vLightmapUv = texcoord2;
    vColor = color;
    gl_Position = mvp * vec4(p, 1.0);
}
