// exercises: ES 1.00 vertex shader, per-fragment lighting setup, uniform mat3 normal matrix, highp default in vertex stage
#version 100

uniform mat4 uModelViewMatrix;
uniform mat4 uProjectionMatrix;
uniform mat3 uNormalMatrix;

attribute vec3 aVertexPosition;
attribute vec3 aVertexNormal;
attribute vec2 aTextureCoord;

varying vec3 vNormal;
varying vec3 vEyePos;
varying vec2 vTextureCoord;

void main()
{
    vec4 eye = uModelViewMatrix * vec4(aVertexPosition, 1.0);
    vEyePos = eye.xyz;
    vNormal = uNormalMatrix * aVertexNormal;
    vTextureCoord = aTextureCoord;
    gl_Position = uProjectionMatrix * eye;
}
