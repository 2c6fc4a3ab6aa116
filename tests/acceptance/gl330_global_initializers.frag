// exercises: GLSL 3.30 fragment globals initialised from inputs, uniforms and a texture read (vec3 N = normalize(Normal), vec4 albedo = texture(...)), used by two helper functions
#version 330 core
in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;
out vec4 FragColor;

uniform sampler2D texture_diffuse1;
uniform vec3 lightPos;
uniform vec3 viewPos;

vec3 N = normalize(Normal);
vec3 V = normalize(viewPos - FragPos);
vec4 albedo = texture(texture_diffuse1, TexCoords);

vec3 diffuse(vec3 L)
{
    return albedo.rgb * max(dot(N, L), 0.0);
}

float specular(vec3 L)
{
    return pow(max(dot(N, normalize(L + V)), 0.0), 32.0);
}

void main()
{
    vec3 L = normalize(lightPos - FragPos);
    FragColor = vec4(0.1 * albedo.rgb + diffuse(L) + vec3(0.4) * specular(L), albedo.a);
}
