#version 300 es
// exercises: ESSL 3.00 LearnOpenGL-style PBR: GGX normal distribution, Schlick-GGX geometry (Smith), Fresnel-Schlick with pow(1 - cos, 5) on a clamped base, uniform arrays of light positions/colours, constant-bound light loop, Reinhard tone map and gamma, const float PI
precision highp float;

const float PI = 3.14159265359;
const int NUM_LIGHTS = 4;

uniform vec3 albedo;
uniform float metallic;
uniform float roughness;
uniform float ao;
uniform vec3 lightPositions[NUM_LIGHTS];
uniform vec3 lightColors[NUM_LIGHTS];
uniform vec3 camPos;

in vec3 WorldPos;
in vec3 Normal;
in vec2 TexCoords;
out vec4 FragColor;

float DistributionGGX(vec3 N, vec3 H, float rough) {
    float a = rough * rough;
    float a2 = a * a;
    float NdotH = max(dot(N, H), 0.0);
    float denom = NdotH * NdotH * (a2 - 1.0) + 1.0;
    return a2 / (PI * denom * denom);
}

float GeometrySchlickGGX(float NdotV, float rough) {
    float r = rough + 1.0;
    float k = r * r / 8.0;
    return NdotV / (NdotV * (1.0 - k) + k);
}

float GeometrySmith(vec3 N, vec3 V, vec3 L, float rough) {
    return GeometrySchlickGGX(max(dot(N, V), 0.0), rough) * GeometrySchlickGGX(max(dot(N, L), 0.0), rough);
}

vec3 fresnelSchlick(float cosTheta, vec3 F0) {
    return F0 + (1.0 - F0) * pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);
}

void main() {
    vec3 N = normalize(Normal + vec3(TexCoords - 0.5, 0.0) * 0.5 + vec3(0.0, 0.0, 1e-3));
    vec3 V = normalize(camPos - WorldPos + vec3(0.0, 0.0, 1e-3));
    vec3 F0 = mix(vec3(0.04), albedo, metallic);
    vec3 Lo = vec3(0.0);
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        vec3 toL = lightPositions[i] - WorldPos + vec3(0.3 * float(i), 0.5, 1.0);
        vec3 L = normalize(toL);
        vec3 H = normalize(V + L);
        float attenuation = 1.0 / (1.0 + dot(toL, toL));
        vec3 radiance = (lightColors[i] + 0.2) * attenuation * 4.0;
        float NDF = DistributionGGX(N, H, max(roughness, 0.05));
        float G = GeometrySmith(N, V, L, roughness);
        vec3 F = fresnelSchlick(max(dot(H, V), 0.0), F0);
        vec3 specular = NDF * G * F / (4.0 * max(dot(N, V), 0.0) * max(dot(N, L), 0.0) + 0.0001);
        vec3 kD = (vec3(1.0) - F) * (1.0 - metallic);
        Lo += (kD * albedo / PI + specular) * radiance * max(dot(N, L), 0.0);
    }
    vec3 color = vec3(0.03) * albedo * ao + Lo;
    color = color / (color + vec3(1.0));
    color = pow(color, vec3(1.0 / 2.2));
    FragColor = vec4(color, 1.0);
}
