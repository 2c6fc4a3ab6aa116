// exercises: GLSL 1.50 physically based shading: GGX normal distribution, Smith-Schlick geometry, Schlick Fresnel with pow(1 - cos, 5) on clamped bases, metallic/roughness from a texture, energy-conserving kd, Reinhard + gamma output
#version 150

const float PI = 3.14159265359;

uniform sampler2D albedoMap;
uniform sampler2D metalRoughMap;
uniform vec3 lightPos;
uniform vec3 camPos;
uniform vec3 lightColor;

in vec3 worldPos;
in vec3 normal;
in vec2 uv;
out vec4 fragColor;

float distributionGGX(vec3 n, vec3 h, float roughness)
{
    float a = roughness * roughness;
    float a2 = a * a;
    float nh = max(dot(n, h), 0.0);
    float d = nh * nh * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

float geometrySchlickGGX(float nv, float roughness)
{
    float r = roughness + 1.0;
    float k = r * r / 8.0;
    return nv / (nv * (1.0 - k) + k);
}

vec3 fresnelSchlick(float cosTheta, vec3 f0)
{
    return f0 + (1.0 - f0) * pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);
}

void main()
{
    vec3 albedo = pow(texture(albedoMap, uv).rgb + 0.01, vec3(2.2));
    vec2 mr = texture(metalRoughMap, uv).bg;
    float metallic = mr.x;
    float roughness = clamp(mr.y, 0.1, 1.0);
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 v = normalize(camPos - worldPos);
    vec3 l = normalize(lightPos - worldPos);
    vec3 h = normalize(v + l);
    vec3 f0 = mix(vec3(0.04), albedo, metallic);
    float nv = max(dot(n, v), 0.0);
    float nl = max(dot(n, l), 0.0);
    float ndf = distributionGGX(n, h, roughness);
    float g = geometrySchlickGGX(nv, roughness) * geometrySchlickGGX(nl, roughness);
    vec3 f = fresnelSchlick(max(dot(h, v), 0.0), f0);
    vec3 spec = ndf * g * f / (4.0 * nv * nl + 0.001);
    vec3 kd = (vec3(1.0) - f) * (1.0 - metallic);
    vec3 c = (kd * albedo / PI + spec) * lightColor * nl * 2.5 + albedo * 0.03;
    c = c / (c + vec3(1.0));
    fragColor = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
}
