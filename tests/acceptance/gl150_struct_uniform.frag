// exercises: GLSL 1.50 uniform of a struct type (material) and an array of struct uniforms (two directional lights), struct members accessed in a loop, defaults guarded against zeroed members (constant ambient, constant light fallback)
#version 150

struct Material {
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

struct DirLight {
    vec3 direction;
    vec3 color;
};

uniform Material material;
uniform DirLight dirLights[2];
uniform sampler2D diffuseMap;

in vec3 normal;
in vec3 viewDir;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 v = normalize(viewDir - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 albedo = texture(diffuseMap, uv).rgb * (material.diffuse + 0.5);
    vec3 c = albedo * 0.2;
    for (int i = 0; i < 2; i++) {
        vec3 l = normalize(dirLights[i].direction + vec3(0.3, 0.4, 0.8));
        vec3 h = normalize(l + v);
        vec3 lc = dirLights[i].color + vec3(0.4);
        c += lc * (albedo * max(dot(n, l), 0.0)
                 + (material.specular + 0.2) * pow(max(dot(n, h), 0.0), material.shininess + 16.0));
    }
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
