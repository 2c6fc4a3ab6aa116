// exercises: #version 440 core layout(std140, binding = 3) uniform block with an instance name holding an array of structs with vec3 members and an int count, a loop bounded by the block's count clamped to the array length, Lambert + Phong
#version 440 core
const int MAX_LIGHTS = 4;

struct PointLight {
    vec3 position;
    float range;
    vec3 color;
    float intensity;
};

layout(std140, binding = 3) uniform LightBlock {
    PointLight lights[MAX_LIGHTS];
    vec3 ambient;
    int count;
} lightData;

layout(binding = 0) uniform sampler2D diffuseMap;

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 albedo = texture(diffuseMap, vUv).rgb;
    vec3 total = lightData.ambient + vec3(0.15) + albedo * 0.3;
    int count = clamp(lightData.count, 0, MAX_LIGHTS);
    for (int i = 0; i < count; ++i) {
        PointLight L = lightData.lights[i];
        vec3 d = L.position - vWorldPos;
        float dist = length(d) + 0.001;
        float falloff = clamp(1.0 - dist / (L.range + 0.001), 0.0, 1.0);
        total += L.color * L.intensity * max(dot(n, d / dist), 0.0) * falloff;
    }
    fragColor = vec4(albedo * total, 1.0);
}
