// exercises: #version 400 core the `precise` qualifier on locals and on an out parameter, Horner polynomial evaluation, fma-style a * b + c chains, a Schlick Fresnel approximation, inout parameter
// pending: E0300 GLSL error: Expected RightParen, found Identifier("precise") on a `precise out` parameter; `precise` on a local gives "Unknown variable: precise"
#version 400 core
uniform sampler2D albedoMap;
uniform vec3 viewPos;

in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;
out vec4 FragColor;

void fresnelTerms(float cosTheta, precise out float schlick, inout float weight)
{
    precise float m = 1.0 - cosTheta;
    precise float m2 = m * m;
    schlick = 0.04 + 0.96 * m2 * m2 * m;
    weight = weight * 0.5 + schlick * 0.5;
}

float horner(float x)
{
    // 1 - x^2/2 + x^4/24 - x^6/720, the cosine series
    precise float x2 = x * x;
    precise float r = ((-1.0 / 720.0) * x2 + 1.0 / 24.0) * x2 - 0.5;
    return r * x2 + 1.0;
}

void main()
{
    vec3 n = normalize(Normal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 v = normalize(viewPos - FragPos);
    float cosTheta = clamp(dot(n, v), 0.0, 1.0);
    float schlick;
    float weight = 1.0;
    fresnelTerms(cosTheta, schlick, weight);
    precise vec3 albedo = texture(albedoMap, TexCoords).rgb;
    float band = horner(TexCoords.x * 3.0) * 0.5 + 0.5;
    FragColor = vec4(albedo * (1.0 - schlick) * band + vec3(weight) * 0.3, 1.0);
}
