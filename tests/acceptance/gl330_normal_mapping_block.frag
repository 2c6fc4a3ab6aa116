// exercises: `in VS_OUT {...} fs_in;` in 3.30, vec4 sampleTex(sampler2D t, vec2 uv) helper, #ifdef toggle, uniform bool normalMapping in if
#version 330 core
#define GAMMA_CORRECT
out vec4 FragColor;

in VS_OUT {
    vec3 FragPos;
    vec2 TexCoords;
    vec3 TangentLightPos;
    vec3 TangentViewPos;
    vec3 TangentFragPos;
} fs_in;

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;
uniform bool normalMapping;

vec4 sampleTex(sampler2D t, vec2 uv) { return texture(t, uv); }

void main()
{
    vec3 normal = vec3(0.0, 0.0, 1.0);
    if (normalMapping)
        normal = normalize(sampleTex(normalMap, fs_in.TexCoords).rgb * 2.0 - 1.0);

    vec3 color = sampleTex(diffuseMap, fs_in.TexCoords).rgb;
    vec3 lightDir = normalize(fs_in.TangentLightPos - fs_in.TangentFragPos);
    vec3 viewDir = normalize(fs_in.TangentViewPos - fs_in.TangentFragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);

    vec3 ambient = 0.1 * color;
    vec3 diffuse = max(dot(lightDir, normal), 0.0) * color;
    vec3 specular = vec3(0.2) * pow(max(dot(normal, halfwayDir), 0.0), 32.0);
    vec3 result = ambient + diffuse + specular;
#ifdef GAMMA_CORRECT
    result = pow(result, vec3(1.0 / 2.2));
#endif
    FragColor = vec4(result, 1.0);
}
