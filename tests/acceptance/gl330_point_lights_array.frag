// exercises: uniform vec3 lightPos[4] / lightColor[4] arrays, uniform int active light count, loop with break, Blinn-Phong
#version 330 core
out vec4 FragColor;

in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;

uniform sampler2D diffuseTexture;
uniform vec3 lightPos[4];
uniform vec3 lightColor[4];
uniform int numLights;
uniform vec3 viewPos;

void main()
{
    vec3 color = texture(diffuseTexture, TexCoords).rgb;
    vec3 normal = normalize(Normal);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 lighting = 0.05 * color;
    for (int i = 0; i < 4; i++) {
        if (i >= numLights)
            break;
        vec3 lightDir = normalize(lightPos[i] - FragPos);
        float diff = max(dot(lightDir, normal), 0.0);
        vec3 halfway = normalize(lightDir + viewDir);
        float spec = pow(max(dot(normal, halfway), 0.0), 64.0);
        float dist = length(FragPos - lightPos[i]);
        lighting += (diff * color + spec) * lightColor[i] / (dist * dist);
    }
    FragColor = vec4(lighting, 1.0);
}
