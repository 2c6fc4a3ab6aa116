#version 300 es
// exercises: ES 3.00 multiple render targets, layout(location = N) out (required for >1 output in ES), gloss in alpha
precision highp float;

uniform sampler2D albedoMap;
uniform sampler2D glossMap;

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outPosition;

void main()
{
    outAlbedo = vec4(texture(albedoMap, vUv).rgb, texture(glossMap, vUv).r);
    outNormal = vec4(normalize(vNormal) * 0.5 + 0.5, 1.0);
    outPosition = vec4(vWorldPos, 1.0);
}
