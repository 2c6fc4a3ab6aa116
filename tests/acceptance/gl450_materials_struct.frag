// exercises: #version 450 core LearnOpenGL materials: a uniform Material struct and a uniform Light struct (members default to zero, guarded by max() and constants), a loose objectColor, ambient/diffuse/specular terms, member access on uniform structs
#version 450 core
struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

struct Light {
    vec3 position;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

uniform Material material;
uniform Light light;
uniform vec3 objectColor;
uniform vec3 viewPos;

in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;

void main()
{
    vec3 ambient = (light.ambient + 0.2) * (material.ambient + objectColor * 0.5);
    vec3 norm = normalize(Normal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 lightDir = normalize(light.position + vec3(0.6, 0.8, 2.0) - FragPos);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 diffuse = (light.diffuse + 0.6) * diff * (material.diffuse + objectColor);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), max(material.shininess, 8.0));
    vec3 specular = (light.specular + 0.5) * spec * (material.specular + 0.3);
    FragColor = vec4((ambient + diffuse + specular) * 0.8, 1.0);
}
