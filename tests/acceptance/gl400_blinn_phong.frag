// exercises: #version 400 core, struct Light uniform, gamma-correct Blinn-Phong, uniform bool gamma, samplers without binding
#version 400 core
out vec4 FragColor;

in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;

struct Light {
    vec3 position;
    vec3 color;
};

uniform Light light;
uniform sampler2D floorTexture;
uniform vec3 viewPos;
uniform bool gamma;

vec3 BlinnPhong(vec3 normal, vec3 fragPos, vec3 lightPos, vec3 lightColor)
{
    vec3 lightDir = normalize(lightPos - fragPos);
    float diff = max(dot(lightDir, normal), 0.0);
    vec3 diffuse = diff * lightColor;
    vec3 viewDir = normalize(viewPos - fragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), 64.0);
    vec3 specular = spec * lightColor;
    float distance = length(lightPos - fragPos);
    float attenuation = 1.0 / (gamma ? distance * distance : distance);
    return (diffuse + specular) * attenuation;
}

void main()
{
    vec3 color = texture(floorTexture, TexCoords).rgb;
    vec3 lighting = BlinnPhong(normalize(Normal), FragPos, light.position, light.color);
    color *= lighting;
    if (gamma)
        color = pow(color, vec3(1.0 / 2.2));
    FragColor = vec4(color, 1.0);
}
