// exercises: G-buffer fill with three fragment outputs with explicit layout(location) (mixed with unlocated style elsewhere), struct Material with samplers
#version 330 core
layout (location = 0) out vec3 gPosition;
layout (location = 1) out vec3 gNormal;
layout (location = 2) out vec4 gAlbedoSpec;

in vec2 TexCoords;
in vec3 FragPos;
in vec3 Normal;

struct Material {
    sampler2D texture_diffuse1;
    sampler2D texture_specular1;
};
uniform Material material;

void main()
{
    gPosition = FragPos;
    gNormal = normalize(Normal);
    gAlbedoSpec.rgb = texture(material.texture_diffuse1, TexCoords).rgb;
    gAlbedoSpec.a = texture(material.texture_specular1, TexCoords).r;
}
