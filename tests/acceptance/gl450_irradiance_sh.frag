// exercises: #version 450 core diffuse irradiance from 9 spherical-harmonic coefficients in a uniform vec3 array, the standard SH basis constants, a samplerCube specular term with textureLod by roughness, albedo map
#version 450 core
layout(binding = 0) uniform samplerCube prefilterMap;
layout(binding = 1) uniform sampler2D albedoMap;
uniform vec3 sh[9];
uniform vec3 camPos;
uniform float roughness;

in vec3 WorldPos;
in vec3 Normal;
in vec2 TexCoords;
out vec4 FragColor;

vec3 irradianceSH(vec3 n)
{
    return sh[0] * 0.282095
         + sh[1] * 0.488603 * n.y
         + sh[2] * 0.488603 * n.z
         + sh[3] * 0.488603 * n.x
         + sh[4] * 1.092548 * n.x * n.y
         + sh[5] * 1.092548 * n.y * n.z
         + sh[6] * 0.315392 * (3.0 * n.z * n.z - 1.0)
         + sh[7] * 1.092548 * n.x * n.z
         + sh[8] * 0.546274 * (n.x * n.x - n.y * n.y);
}

void main()
{
    vec3 n = normalize(Normal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 v = normalize(camPos - WorldPos);
    vec3 r = reflect(-v, n);
    vec3 albedo = texture(albedoMap, TexCoords).rgb;
    vec3 diffuse = max(irradianceSH(n), 0.0) * albedo;
    vec3 specular = textureLod(prefilterMap, r, roughness * 4.0).rgb;
    float f = 0.04 + 0.96 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
    vec3 c = diffuse * (1.0 - f) + specular * f;
    FragColor = vec4(c / (c + 1.0) * 1.5, 1.0);
}
