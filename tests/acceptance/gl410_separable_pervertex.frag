// exercises: #version 410 core a separable-program fragment stage: inputs matched to the vertex stage by layout(location) although their names differ (outNormal/outUv against outNormal/outUv), a hemisphere light
#version 410 core
layout(location = 0) in vec3 outNormal;
layout(location = 1) in vec2 outUv;
layout(location = 0) out vec4 fragColor;

uniform sampler2D baseMap;
uniform vec3 skyColor;

void main()
{
    vec3 n = normalize(outNormal + vec3(0.0, 0.0, 0.01));
    float hemi = n.y * 0.5 + 0.5;
    vec3 light = mix(vec3(0.2, 0.15, 0.1), skyColor + 0.2, hemi) + max(n.z, 0.0) * 0.5;
    fragColor = vec4(texture(baseMap, outUv).rgb * light, 1.0);
}
