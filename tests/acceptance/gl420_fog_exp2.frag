// exercises: #version 420 core fog: eye-space depth reconstructed from gl_FragCoord.z / gl_FragCoord.w, linear, exp and exp2 fog factors with exp() and exp2(), height fog from a world-space y, mix towards a fog colour
#version 420 core
layout(binding = 0) uniform sampler2D diffuseMap;
uniform vec3 fogColor;
uniform float fogDensity;

in vec3 vWorldPos;
in vec2 vUv;
out vec4 FragColor;

const float LOG2E = 1.442695;

void main()
{
    vec3 color = texture(diffuseMap, vUv).rgb;
    float z = gl_FragCoord.z / gl_FragCoord.w + vWorldPos.z * 4.0;
    float linearFog = clamp((5.0 - z) / (5.0 - 0.5), 0.0, 1.0);
    float d = fogDensity * 0.6;
    float expFog = exp(-d * z);
    float exp2Fog = clamp(exp2(-d * d * z * z * LOG2E), 0.0, 1.0);
    float height = smoothstep(0.0, 1.0, vWorldPos.y);
    float f = mix(linearFog * expFog, exp2Fog, height);
    FragColor = vec4(mix(fogColor, color, f), 1.0);
}
