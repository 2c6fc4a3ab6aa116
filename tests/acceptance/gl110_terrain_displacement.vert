// exercises: GLSL 1.10 vertex texture fetch (terrain displacement) with texture2DLod under #extension GL_ARB_shader_texture_lod, central differences for the normal from four more taps, attribute/varying, uniform mat4 and mat3
#version 110
#extension GL_ARB_shader_texture_lod : enable

uniform sampler2D heightMap;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform float heightScale;
uniform float texelSize;

attribute vec3 position; // grid in the xz plane
attribute vec2 texCoord;

varying vec2 vTexCoord;
varying vec3 vNormal;
varying float vHeight;

float heightAt(vec2 uv)
{
    return texture2DLod(heightMap, uv, 0.0).r * heightScale;
}

void main()
{
    float h = heightAt(texCoord);
    float hl = heightAt(texCoord - vec2(texelSize, 0.0));
    float hr = heightAt(texCoord + vec2(texelSize, 0.0));
    float hd = heightAt(texCoord - vec2(0.0, texelSize));
    float hu = heightAt(texCoord + vec2(0.0, texelSize));
    vec3 n = normalize(vec3(hl - hr, 2.0 * texelSize, hd - hu));

    vTexCoord = texCoord;
    vNormal = normalMatrix * n;
    vHeight = h;
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position.x, h, position.z, 1.0);
}
