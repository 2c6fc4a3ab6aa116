// exercises: #version 440 core deferred lighting pass reading G-buffer textures (position, normal, albedo + specular in alpha), a local array of Light structs built with an array constructor of struct constructors, linear/quadratic attenuation, .length() of the array
#version 440 core
layout(binding = 0) uniform sampler2D gPosition;
layout(binding = 1) uniform sampler2D gNormal;
layout(binding = 2) uniform sampler2D gAlbedoSpec;
uniform vec3 viewPos;

in vec2 TexCoords;
out vec4 FragColor;

struct Light {
    vec3 Position;
    vec3 Color;
    float Linear;
    float Quadratic;
};

void main()
{
    Light lights[3] = Light[3](
        Light(vec3(0.2, 0.3, 0.8), vec3(1.0, 0.8, 0.6), 0.7, 1.8),
        Light(vec3(0.8, 0.6, 0.5), vec3(0.3, 0.6, 1.0), 0.35, 0.44),
        Light(vec3(0.5, 0.9, 0.3), vec3(0.6, 1.0, 0.4), 0.22, 0.20));
    vec3 FragPos = texture(gPosition, TexCoords).rgb;
    vec3 Normal = normalize(texture(gNormal, TexCoords).rgb * 2.0 - 1.0 + vec3(0.0, 0.0, 1.2));
    vec4 albedoSpec = texture(gAlbedoSpec, TexCoords);
    vec3 Diffuse = albedoSpec.rgb;
    float Specular = albedoSpec.a;

    vec3 lighting = Diffuse * 0.1;
    vec3 viewDir = normalize(viewPos - FragPos);
    for (int i = 0; i < lights.length(); ++i) {
        vec3 lightDir = normalize(lights[i].Position - FragPos + vec3(0.0, 0.0, 0.5));
        vec3 diffuse = max(dot(Normal, lightDir), 0.0) * Diffuse * lights[i].Color;
        vec3 halfwayDir = normalize(lightDir + viewDir);
        float spec = pow(max(dot(Normal, halfwayDir), 0.0), 16.0);
        vec3 specular = lights[i].Color * spec * Specular;
        float distance = length(lights[i].Position - FragPos);
        float attenuation = 1.0 / (1.0 + lights[i].Linear * distance + lights[i].Quadratic * distance * distance);
        lighting += (diffuse + specular) * attenuation;
    }
    FragColor = vec4(lighting, 1.0);
}
