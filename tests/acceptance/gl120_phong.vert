// exercises: #version 120, eye-space lighting setup, uniform mat3 normalMatrix, several varyings
#version 120

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec3 lightPosition; // eye space

attribute vec3 inPosition;
attribute vec3 inNormal;

varying vec3 N;
varying vec3 L;
varying vec3 V;

void main()
{
    vec4 eyePos = modelViewMatrix * vec4(inPosition, 1.0);
    N = normalMatrix * inNormal;
    L = lightPosition - eyePos.xyz;
    V = -eyePos.xyz;
    gl_Position = projectionMatrix * eyePos;
}
