// exercises: #version 150 core, input block with mat3 member, world-space normal mapping, multiple sampler2D
#version 150 core

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;
uniform vec3 lightPos;
uniform vec3 viewPos;

in VS_OUT {
    vec3 FragPos;
    vec2 TexCoords;
    mat3 TBN;
} fs_in;

out vec4 FragColor;

void main()
{
    vec3 n = texture(normalMap, fs_in.TexCoords).rgb * 2.0 - 1.0;
    n = normalize(fs_in.TBN * n);

    vec3 color = texture(diffuseMap, fs_in.TexCoords).rgb;
    vec3 l = normalize(lightPos - fs_in.FragPos);
    vec3 v = normalize(viewPos - fs_in.FragPos);
    vec3 h = normalize(l + v);

    vec3 result = color * (0.1 + max(dot(n, l), 0.0)) + vec3(0.2) * pow(max(dot(n, h), 0.0), 32.0);
    FragColor = vec4(result, 1.0);
}
