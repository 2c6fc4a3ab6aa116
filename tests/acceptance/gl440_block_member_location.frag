// exercises: #version 440 core an input interface block with layout(location = 0) on the block and layout(location = 4) on one member, matching the vertex stage's block by name and locations, a hemisphere-lit textured surface
#version 440 core
layout(location = 0) in Surface {
    vec3 worldPos;
    vec3 normal;
    layout(location = 4) vec2 uv;
} fs_in;

layout(binding = 0) uniform sampler2D albedoMap;
uniform vec3 lightPos;
layout(location = 0) out vec4 FragColor;

void main()
{
    vec3 n = normalize(fs_in.normal + vec3(0.0, 0.0, 0.01));
    vec3 l = normalize(lightPos - fs_in.worldPos);
    float hemi = 0.5 + 0.5 * n.y;
    vec3 c = texture(albedoMap, fs_in.uv).rgb;
    FragColor = vec4(c * (0.2 + 0.3 * hemi + 0.6 * max(dot(n, l), 0.0)), 1.0);
}
