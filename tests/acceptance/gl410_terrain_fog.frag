// exercises: #version 410 core fragment with layout(location) inputs and output, height-based texture blending with smoothstep, exponential-squared fog, texture() in uniform control flow
#version 410 core
layout(location = 0) in vec2 vUv;
layout(location = 1) in float vHeight;
layout(location = 2) in float vFogDepth;

layout(location = 0) out vec4 fragColor;

uniform sampler2D sandMap;
uniform sampler2D grassMap;
uniform sampler2D snowMap;
uniform vec3 fogColor;
uniform float fogDensity;
uniform float detailTiling;

void main()
{
    vec2 st = vUv * detailTiling;
    vec3 sand = texture(sandMap, st).rgb;
    vec3 grass = texture(grassMap, st).rgb;
    vec3 snow = texture(snowMap, st).rgb;
    vec3 c = mix(sand, grass, smoothstep(0.15, 0.25, vHeight));
    c = mix(c, snow, smoothstep(0.65, 0.8, vHeight));
    float f = exp(-pow(fogDensity * vFogDepth, 2.0));
    fragColor = vec4(mix(fogColor, c, clamp(f, 0.0, 1.0)), 1.0);
}
