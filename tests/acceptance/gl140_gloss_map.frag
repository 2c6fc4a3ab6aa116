// exercises: gloss map (specular mask from a separate texture), point light, uniform float initialiser
#version 140

uniform sampler2D diffuseMap;
uniform sampler2D glossMap;
uniform vec3 lightPos;
uniform vec3 eyePos;
uniform float specularPower = 64.0;
uniform float specularScale = 1.0;

in vec3 worldPos;
in vec3 worldNormal;
in vec2 uv;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(worldNormal);
    vec3 l = normalize(lightPos - worldPos);
    vec3 v = normalize(eyePos - worldPos);
    vec3 h = normalize(l + v);

    vec3 albedo = texture(diffuseMap, uv).rgb;
    float gloss = texture(glossMap, uv).r;

    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), specularPower) * gloss * specularScale;

    fragColor = vec4(albedo * (0.1 + diff) + vec3(spec), 1.0);
}
