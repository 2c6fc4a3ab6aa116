// exercises: #version 450 core LearnOpenGL light casters: directional, point (constant/linear/quadratic attenuation) and spot light (inner/outer cut-off with clamp) as functions over loose uniforms, diffuse and specular maps, Phong reflect()
#version 450 core
layout(binding = 0) uniform sampler2D diffuseMap;
layout(binding = 1) uniform sampler2D specularMap;

uniform vec3 viewPos;
uniform vec3 lightPos;
uniform vec3 dirLightDirection;
uniform vec3 spotDirection;
uniform float cutOff;
uniform float outerCutOff;
uniform float shininess;

in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;
out vec4 FragColor;

vec3 shade(vec3 lightDir, vec3 normal, vec3 viewDir, vec3 diffColor, vec3 specColor)
{
    float diff = max(dot(normal, lightDir), 0.0);
    vec3 reflectDir = reflect(-lightDir, normal);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), 4.0 + shininess * 32.0);
    return diff * diffColor + spec * specColor;
}

void main()
{
    vec3 norm = normalize(Normal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 viewDir = normalize(viewPos - FragPos + vec3(0.0, 0.0, 1.0));
    vec3 diffColor = texture(diffuseMap, TexCoords).rgb;
    vec3 specColor = texture(specularMap, TexCoords).ggg;

    vec3 result = 0.1 * diffColor;
    vec3 dirL = normalize(-dirLightDirection + vec3(0.0, 0.0, 1.5));
    result += 0.4 * shade(dirL, norm, viewDir, diffColor, specColor);

    vec3 toLight = lightPos - FragPos;
    float distance = length(toLight);
    float attenuation = 1.0 / (1.0 + 0.09 * distance + 0.032 * distance * distance);
    result += attenuation * shade(toLight / distance, norm, viewDir, diffColor, specColor);

    vec3 spotL = normalize(vec3(0.0, 0.0, 2.0) - FragPos);
    float theta = dot(spotL, normalize(-(spotDirection - vec3(0.5, 0.5, 2.0))));
    float inner = 0.9 + 0.05 * cutOff;
    float outer = inner - 0.05 - 0.1 * outerCutOff;
    float intensity = clamp((theta - outer) / (inner - outer), 0.0, 1.0);
    result += intensity * 0.6 * shade(spotL, norm, viewDir, diffColor, specColor);
    FragColor = vec4(result, 1.0);
}
