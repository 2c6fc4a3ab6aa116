// exercises: #version 420 core cel (toon) shading: smooth-edged diffuse bands built from smoothstep around fixed thresholds, a specular blob, a rim term, a uniform band count, layout(binding) sampler
#version 420 core
layout(binding = 0) uniform sampler2D albedoMap;
uniform vec3 lightDir;
uniform vec3 viewPos;
uniform int bands;

in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;
out vec4 FragColor;

float band(float x, float edge)
{
    return smoothstep(edge - 0.03, edge + 0.03, x);
}

void main()
{
    vec3 n = normalize(Normal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 l = normalize(-lightDir + vec3(0.0, 0.0, 2.0));
    vec3 v = normalize(viewPos - FragPos);
    float ndl = max(dot(n, l), 0.0);
    float level = 0.0;
    float count = float(max(bands, 1) + 1);
    for (int i = 1; i <= 4; ++i)
        level += band(ndl, float(i) / (count + 2.0)) / 4.0;
    vec3 h = normalize(l + v);
    float spec = band(pow(max(dot(n, h), 0.0), 32.0), 0.5);
    float rim = band(1.0 - max(dot(n, v), 0.0), 0.7) * 0.3;
    vec3 albedo = texture(albedoMap, TexCoords).rgb;
    FragColor = vec4(albedo * (0.25 + 0.75 * level) + vec3(spec * 0.4 + rim), 1.0);
}
