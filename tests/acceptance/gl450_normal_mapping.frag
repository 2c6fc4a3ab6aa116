// exercises: #version 450 core normal-mapping fragment stage: tangent-space normal map decode (rgb * 2 - 1), Blinn-Phong in tangent space, layout(location) inputs matching the vertex stage, layout(binding) samplers
#version 450 core
layout(location = 0) in vec3 vFragPos;
layout(location = 1) in vec2 vTexCoords;
layout(location = 2) in vec3 vTangentLightPos;
layout(location = 3) in vec3 vTangentViewPos;
layout(location = 4) in vec3 vTangentFragPos;
layout(location = 0) out vec4 FragColor;

layout(binding = 0) uniform sampler2D diffuseMap;
layout(binding = 1) uniform sampler2D normalMap;

void main()
{
    vec3 normal = texture(normalMap, vTexCoords).rgb;
    normal = normalize(normal * 2.0 - 1.0 + vec3(0.0, 0.0, 1.0));
    vec3 color = texture(diffuseMap, vTexCoords).rgb;
    vec3 ambient = 0.1 * color;
    vec3 lightDir = normalize(vTangentLightPos - vTangentFragPos);
    float diff = max(dot(lightDir, normal), 0.0);
    vec3 viewDir = normalize(vTangentViewPos - vTangentFragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), 32.0);
    FragColor = vec4(ambient + diff * color + vec3(0.2) * spec, 1.0);
}
