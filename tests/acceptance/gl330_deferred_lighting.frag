// exercises: deferred shading pass reading a G-buffer, struct Light array with #define NR_LIGHTS 32, radius culling, uniform int debug mode
#version 330 core
out vec4 FragColor;

in vec2 TexCoords;

uniform sampler2D gPosition;
uniform sampler2D gNormal;
uniform sampler2D gAlbedoSpec;

struct Light {
    vec3 Position;
    vec3 Color;
    float Linear;
    float Quadratic;
    float Radius;
};
#define NR_LIGHTS 32
uniform Light lights[NR_LIGHTS];
uniform vec3 viewPos;
uniform int debugMode;

void main()
{
    vec3 FragPos = texture(gPosition, TexCoords).rgb;
    vec3 Normal = texture(gNormal, TexCoords).rgb;
    vec3 Diffuse = texture(gAlbedoSpec, TexCoords).rgb;
    float Specular = texture(gAlbedoSpec, TexCoords).a;

    if (debugMode == 1) { FragColor = vec4(FragPos, 1.0); return; }
    if (debugMode == 2) { FragColor = vec4(Normal, 1.0); return; }

    vec3 lighting = Diffuse * 0.1;
    vec3 viewDir = normalize(viewPos - FragPos);
    for (int i = 0; i < NR_LIGHTS; ++i) {
        float distance = length(lights[i].Position - FragPos);
        if (distance < lights[i].Radius) {
            vec3 lightDir = normalize(lights[i].Position - FragPos);
            vec3 diffuse = max(dot(Normal, lightDir), 0.0) * Diffuse * lights[i].Color;
            vec3 halfwayDir = normalize(lightDir + viewDir);
            float spec = pow(max(dot(Normal, halfwayDir), 0.0), 16.0);
            vec3 specular = lights[i].Color * spec * Specular;
            float attenuation = 1.0 / (1.0 + lights[i].Linear * distance + lights[i].Quadratic * distance * distance);
            lighting += (diffuse + specular) * attenuation;
        }
    }
    FragColor = vec4(lighting, 1.0);
}
