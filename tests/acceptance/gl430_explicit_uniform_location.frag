// exercises: #version 430 core explicit uniform locations (layout(location = N) uniform) on float, vec3, vec4 and a sampler with layout(binding = N) too, layout(location = 0) in/out, a rim light
#version 430 core
layout(location = 0) uniform vec3 rimColor;
layout(location = 1) uniform float rimPower;
layout(location = 2) uniform vec4 baseTint;
layout(location = 3, binding = 0) uniform sampler2D diffuseMap;

layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec3 vViewDir;
layout(location = 2) in vec2 vUv;
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.6));
    vec3 v = normalize(vViewDir - 0.5 + vec3(0.0, 0.0, 0.8));
    float rim = pow(1.0 - clamp(dot(n, v), 0.0, 1.0), 1.0 + rimPower * 4.0);
    vec3 base = texture(diffuseMap, vUv).rgb * baseTint.rgb;
    outColor = vec4(base + rimColor * rim, baseTint.a);
}
