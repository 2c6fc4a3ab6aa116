// exercises: #version 430 core, toon shading with const band count, struct Light, uniform vec3 array rampColors[3], samplers without layout
#version 430 core
out vec4 FragColor;

in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;

struct Light {
    vec3 position;
    vec3 color;
};

uniform Light light;
uniform vec3 viewPos;
uniform sampler2D albedoMap;
uniform vec3 rampColors[3];
uniform float outlineThreshold = 0.25;

const int BANDS = 3;

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(light.position - FragPos);
    vec3 v = normalize(viewPos - FragPos);

    float ndotl = max(dot(n, l), 0.0);
    int band = min(int(ndotl * float(BANDS)), BANDS - 1);
    vec3 shade = rampColors[band];

    float spec = step(0.95, dot(n, normalize(l + v)));
    vec3 albedo = texture(albedoMap, TexCoords).rgb;
    vec3 color = albedo * shade * light.color + vec3(spec);

    if (dot(n, v) < outlineThreshold)
        color = vec3(0.0);
    FragColor = vec4(color, 1.0);
}
