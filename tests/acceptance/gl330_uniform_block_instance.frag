// exercises: uniform blocks with instance names (material.diffuse), std140 layout with vec3 members, a second block with an array member
#version 330 core
in vec3 vNormal;
in vec2 vUv;
out vec4 fragColor;
layout(std140) uniform Material {
    vec3 diffuse;
    float shininess;
    vec3 specular;
} material;
uniform Light {
    vec4 position[2];
    vec3 color;
} light;
uniform sampler2D diffuseMap;
void main() {
    vec3 n = normalize(vNormal);
    vec3 l = normalize(light.position[0].xyz);
    float d = max(dot(n, l), 0.0);
    vec3 c = material.diffuse * d * texture(diffuseMap, vUv).rgb + material.specular * pow(d, material.shininess);
    fragColor = vec4(c * light.color, 1.0);
}
