#version 120
// Lab 4: terrain from a height map, displaced in the vertex shader, lit with light 0.

attribute vec3 inPosition;
attribute vec2 inTexCoord;

uniform mat4 projMatrix;
uniform mat4 camMatrix;
uniform mat4 mdlMatrix;
uniform sampler2D heightMap;
uniform float heightScale;

varying vec2 texCoord;
varying vec3 exNormal;   // in view coordinates
varying vec3 exSurface;  // in view coordinates
varying float height;

mat4 modelView = camMatrix * mdlMatrix;   // desktop GLSL runs this before main

float heightAt(vec2 uv)
{
    return texture2D(heightMap, uv).r * heightScale;
}

void main(void)
{
    const float d = 1.0 / 128.0;
    height = heightAt(inTexCoord);
    // The model's plane is z = 0 before the model matrix stands it up: z is "up".
    vec3 p = inPosition + vec3(0.0, 0.0, height);
    float dx = heightAt(inTexCoord + vec2(d, 0.0)) - heightAt(inTexCoord - vec2(d, 0.0));
    float dy = heightAt(inTexCoord + vec2(0.0, d)) - heightAt(inTexCoord - vec2(0.0, d));
    vec3 n = normalize(vec3(-dx, -dy, 2.0 * d * 20.0));

    exNormal = mat3(modelView) * n;
    exSurface = vec3(modelView * vec4(p, 1.0));
    texCoord = inTexCoord;
    gl_Position = projMatrix * modelView * vec4(p, 1.0);
}
