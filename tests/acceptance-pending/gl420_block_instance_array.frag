// exercises: #version 420 core an array of uniform block instances (uniform LightBlock { ... } lights[2];), each element its own buffer binding starting at layout(binding = 1), indexed with constants
// pending: E0210 arrays of uniform blocks are not supported (uniform LightBlock { … } lights[2]; each element could be a buffer of its own)
#version 420 core
layout(std140, binding = 1) uniform LightBlock {
    vec4 position;
    vec4 color;
} lights[2];

layout(binding = 0) uniform sampler2D albedoMap;
in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 sum = vec3(0.2);
    vec3 l0 = normalize(lights[0].position.xyz - vWorldPos + vec3(0.0, 0.0, 1.0));
    vec3 l1 = normalize(lights[1].position.xyz - vWorldPos + vec3(0.0, 0.5, 1.0));
    sum += (lights[0].color.rgb + 0.3) * max(dot(n, l0), 0.0);
    sum += (lights[1].color.rgb + 0.2) * max(dot(n, l1), 0.0);
    FragColor = vec4(texture(albedoMap, vUv).rgb * sum * 0.7, 1.0);
}
