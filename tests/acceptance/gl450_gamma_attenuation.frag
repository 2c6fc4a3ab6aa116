// exercises: #version 450 core LearnOpenGL gamma correction: sRGB texture decoded with pow(2.2), Blinn-Phong from an array of four light positions and colours, attenuation 1/d or 1/d^2 chosen by a uniform bool, encoded back with pow(1/2.2)
#version 450 core
layout(binding = 0) uniform sampler2D floorTexture;
uniform vec3 lightPositions[4];
uniform vec3 lightColors[4];
uniform vec3 viewPos;
uniform bool gamma;

layout(location = 0) in vec3 FragPos;
layout(location = 1) in vec3 Normal;
layout(location = 2) in vec2 TexCoords;
layout(location = 0) out vec4 FragColor;

vec3 BlinnPhong(vec3 normal, vec3 fragPos, vec3 lightPos, vec3 lightColor)
{
    vec3 lightDir = normalize(lightPos - fragPos);
    float diff = max(dot(lightDir, normal), 0.0);
    vec3 viewDir = normalize(viewPos - fragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), 64.0);
    float distance = length(lightPos - fragPos);
    float attenuation = 1.0 / (gamma ? distance * distance : distance);
    return (diff + spec) * lightColor * attenuation;
}

void main()
{
    vec3 color = texture(floorTexture, TexCoords).rgb;
    if (gamma)
        color = pow(color, vec3(2.2));
    vec3 n = normalize(Normal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 lighting = vec3(0.0);
    for (int i = 0; i < 4; ++i)
        lighting += BlinnPhong(n, FragPos, lightPositions[i] + vec3(0.0, 0.0, 1.0), lightColors[i]);
    color *= lighting;
    if (gamma)
        color = pow(color, vec3(1.0 / 2.2));
    FragColor = vec4(color, 1.0);
}
