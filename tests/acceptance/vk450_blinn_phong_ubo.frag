// exercises: Vulkan GLSL 4.50 Blinn-Phong with a scene uniform block at layout(set = 0, binding = 1) (std140, vec3 members, an array of light structs), a material block at set 2, separate texture2D/sampler at set 1 combined with sampler2D()
#version 450
struct Light {
    vec4 position; // w = 0 directional
    vec3 color;
    float intensity;
};

layout(set = 0, binding = 1, std140) uniform Scene {
    Light lights[2];
    vec3 cameraPos;
    float ambient;
} scene;

layout(set = 2, binding = 0) uniform Material {
    vec3 specularColor;
    float shininess;
} material;

layout(set = 1, binding = 0) uniform texture2D diffuseTex;
layout(set = 1, binding = 1) uniform sampler diffuseSamp;

layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec2 inUV;
layout(location = 2) in vec3 inWorldPos;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 n = normalize(inNormal);
    vec3 v = normalize(scene.cameraPos - inWorldPos);
    vec3 albedo = texture(sampler2D(diffuseTex, diffuseSamp), inUV).rgb;
    vec3 c = albedo * scene.ambient;
    for (int i = 0; i < 2; i++) {
        Light li = scene.lights[i];
        vec3 l = li.position.w == 0.0 ? normalize(li.position.xyz) : normalize(li.position.xyz - inWorldPos);
        vec3 h = normalize(l + v);
        float d = max(dot(n, l), 0.0);
        float s = pow(max(dot(n, h), 0.0), material.shininess);
        c += li.color * li.intensity * (albedo * d + material.specularColor * s);
    }
    outColor = vec4(c, 1.0);
}
