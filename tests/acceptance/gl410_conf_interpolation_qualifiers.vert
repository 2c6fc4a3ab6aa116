// exercises: GLSL 4.10 interpolation qualifiers on outputs: smooth, flat (float and vec3, provoking vertex's value), noperspective, centroid, centroid with smooth, a flat int, explicit layout(location) on each, paired with its fragment shader (the flat int keeps either stage from being drawn with a generated partner, which would not repeat the qualifiers)
#version 410 core

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texcoord;

uniform mat4 modelViewProjection;

layout(location = 0) smooth out vec2 vUv;
layout(location = 1) flat out vec3 vFlat;
layout(location = 2) noperspective out float vLinear;
layout(location = 3) centroid out vec2 vCentroid;
layout(location = 4) smooth centroid out float vShade;
layout(location = 5) flat out float vFlatScalar;
layout(location = 6) flat out int vOne;

void main()
{
    vUv = texcoord;
    vFlat = normal * 0.5 + 0.5;
    vLinear = texcoord.x;
    vCentroid = texcoord.yx;
    vShade = texcoord.x * texcoord.y;
    vFlatScalar = 0.75;
    vOne = 1;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
