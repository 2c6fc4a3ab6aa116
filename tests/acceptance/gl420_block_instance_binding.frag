// exercises: #version 420 core layout(binding = N) on samplers and on a std140 uniform block with an instance name, layout(location) output, `buffer` as an identifier (a keyword only from 4.30), PBR-lite with a metallic/roughness map
#version 420 core
layout(binding = 0) uniform sampler2D albedoMap;
layout(binding = 1) uniform sampler2D metalRoughMap;

layout(std140, binding = 2) uniform Frame {
    mat4 view;
    vec3 cameraPos;
    float exposure;
    vec3 lightDir;
    vec3 lightColor;
} frame;

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
layout(location = 0) out vec4 outColor;

const float PI = 3.14159265;

void main()
{
    vec3 albedo = texture(albedoMap, vUv).rgb;
    vec2 mr = texture(metalRoughMap, vUv).bg;
    float metallic = mr.x;
    float roughness = max(mr.y, 0.04);

    vec3 N = normalize(vNormal);
    vec3 V = normalize(frame.cameraPos - vWorldPos);
    vec3 L = normalize(-frame.lightDir);
    vec3 H = normalize(V + L);

    float a = roughness * roughness;
    float NdotH = max(dot(N, H), 0.0);
    float d = NdotH * NdotH * (a * a - 1.0) + 1.0;
    float D = a * a / (PI * d * d);
    vec3 F0 = mix(vec3(0.04), albedo, metallic);
    vec3 F = F0 + (1.0 - F0) * pow(1.0 - max(dot(H, V), 0.0), 5.0);
    float NdotL = max(dot(N, L), 0.0);

    vec3 buffer = ((1.0 - metallic) * albedo / PI + D * F * 0.25) * frame.lightColor * NdotL;
    outColor = vec4(vec3(1.0) - exp(-buffer * frame.exposure), 1.0);
}
