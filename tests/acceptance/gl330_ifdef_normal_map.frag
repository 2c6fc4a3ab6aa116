// exercises: #define feature flags, #ifdef/#else/#endif, #if with arithmetic, #ifndef default, macro with arguments
#version 330 core
#define USE_NORMAL_MAP
#define SPECULAR_MODEL 1 // 0 = phong, 1 = blinn
#ifndef MAX_SHININESS
#define MAX_SHININESS 128.0
#endif
#define SATURATE(x) clamp((x), 0.0, 1.0)

out vec4 FragColor;

in vec3 FragPos;
in vec2 TexCoords;
in vec3 Normal;
in vec3 Tangent;

uniform sampler2D diffuseMap;
#ifdef USE_NORMAL_MAP
uniform sampler2D normalMap;
#endif
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform float glossiness;

void main()
{
    vec3 N = normalize(Normal);
#ifdef USE_NORMAL_MAP
    vec3 T = normalize(Tangent - dot(Tangent, N) * N);
    vec3 B = cross(N, T);
    vec3 tn = texture(normalMap, TexCoords).xyz * 2.0 - 1.0;
    N = normalize(mat3(T, B, N) * tn);
#endif
    vec3 L = normalize(lightPos - FragPos);
    vec3 V = normalize(viewPos - FragPos);
    float shininess = glossiness * MAX_SHININESS;
#if SPECULAR_MODEL == 1
    float spec = pow(SATURATE(dot(N, normalize(L + V))), shininess);
#else
    float spec = pow(SATURATE(dot(V, reflect(-L, N))), shininess);
#endif
    vec3 albedo = texture(diffuseMap, TexCoords).rgb;
    FragColor = vec4(albedo * SATURATE(dot(N, L)) + vec3(spec), 1.0);
}
