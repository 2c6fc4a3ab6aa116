// exercises: .vs extension for a vertex stage, #version 120, world-space normal via uniform mat3
#version 120

uniform mat4 worldViewProj;
uniform mat4 world;
uniform mat3 worldNormalMatrix;

attribute vec3 pos;
attribute vec3 norm;
attribute vec2 tex;

varying vec3 vNormal;
varying vec3 vWorldPos;
varying vec2 vTex;

void main()
{
    vNormal = worldNormalMatrix * norm;
    vWorldPos = (world * vec4(pos, 1.0)).xyz;
    vTex = tex;
    gl_Position = worldViewProj * vec4(pos, 1.0);
}
