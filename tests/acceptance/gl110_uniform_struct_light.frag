// exercises: GLSL 1.10 uniform struct (a light and a material, set member by member by the application: glUniform on "light.position"), struct member access on uniforms, defaults that stay lit when the members are zero
#version 110

struct Light {
    vec3 position;
    vec3 color;
    float intensity;
};

struct Material {
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

uniform Light light;
uniform Material material;
uniform sampler2D diffuseMap;

varying vec3 position;
varying vec3 normal;
varying vec2 uv;

void main()
{
    vec3 n = normalize(normal + vec3(0.0, 0.0, 0.8));
    vec3 l = normalize(light.position + vec3(0.3, 0.5, 1.0) - position);
    vec3 lightColor = light.color + vec3(0.7);
    float intensity = light.intensity + 0.8;
    vec3 albedo = texture2D(diffuseMap, uv).rgb * (material.diffuse + vec3(0.8));
    vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
    float spec = pow(max(dot(n, h), 0.0), material.shininess + 16.0);
    vec3 c = albedo * lightColor * max(dot(n, l), 0.0) * intensity + (material.specular + 0.3) * spec;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
