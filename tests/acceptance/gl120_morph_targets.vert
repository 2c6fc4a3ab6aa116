// exercises: GLSL 1.20 morph-target blending: two extra float vec3 attributes blended with uniform weights, mix on vec3 and renormalised normals, a uniform array of weights, vertex positions kept on screen with identity matrices
#version 120

uniform mat4 modelViewProjectionMatrix;
uniform float morphWeights[2];

attribute vec3 position;
attribute vec3 normal;
attribute vec3 tangent;
attribute vec2 texcoord;

varying vec3 vNormal;
varying vec2 vTexCoord;

void main()
{
    vec3 targetA = position + tangent * 0.1;             // the first target's offsets
    vec3 targetB = position * vec3(0.9, 1.05, 1.0);
    vec3 p = position + morphWeights[0] * (targetA - position) + morphWeights[1] * (targetB - position);
    vec3 n = normalize(mix(normal, normal + tangent * 0.3, morphWeights[0]));
    vNormal = n * 0.5 + 0.5;
    vTexCoord = texcoord;
    gl_Position = modelViewProjectionMatrix * vec4(p * 0.9, 1.0);
}
