// exercises: normal mapping in tangent space, two sampler2D uniforms, *2-1 unpacking, Blinn specular
#version 140

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;

in vec2 texCoord;
in vec3 tangentLightPos;
in vec3 tangentViewPos;
in vec3 tangentFragPos;

out vec4 fragColor;

void main()
{
    vec3 normal = texture(normalMap, texCoord).rgb;
    normal = normalize(normal * 2.0 - 1.0);

    vec3 color = texture(diffuseMap, texCoord).rgb;
    vec3 ambient = 0.1 * color;

    vec3 lightDir = normalize(tangentLightPos - tangentFragPos);
    float diff = max(dot(lightDir, normal), 0.0);
    vec3 diffuse = diff * color;

    vec3 viewDir = normalize(tangentViewPos - tangentFragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), 32.0);
    vec3 specular = vec3(0.2) * spec;

    fragColor = vec4(ambient + diffuse + specular, 1.0);
}
