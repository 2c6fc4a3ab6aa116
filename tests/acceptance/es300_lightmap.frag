#version 300 es
// exercises: ES 3.00 multitexturing with two uv sets (base + baked lightmap), uniform float intensity, alpha from base
precision mediump float;

uniform sampler2D baseTexture;
uniform sampler2D lightmapTexture;
uniform float lightmapIntensity;

in vec2 vUv0;
in vec2 vUv1;

out vec4 fragColor;

void main()
{
    vec4 base = texture(baseTexture, vUv0);
    vec3 lm = texture(lightmapTexture, vUv1).rgb * lightmapIntensity;
    fragColor = vec4(base.rgb * lm, base.a);
}
