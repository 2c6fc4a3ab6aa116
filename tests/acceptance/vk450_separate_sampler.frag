// exercises: Vulkan GLSL 4.50 separate images and samplers: layout(set = 1, binding = 0) uniform texture2D and layout(set = 1, binding = 1) uniform sampler combined with sampler2D(tex, samp) in texture(), one sampler shared by two textures, layout(location) in/out
#version 450
layout(set = 1, binding = 0) uniform texture2D albedoTex;
layout(set = 1, binding = 1) uniform texture2D emissiveTex;
layout(set = 1, binding = 2) uniform sampler linearSampler;

layout(location = 0) in vec3 fragNormal;
layout(location = 1) in vec2 fragTexCoord;
layout(location = 2) in vec3 fragWorldPos;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 n = normalize(fragNormal);
    vec3 l = normalize(vec3(0.4, 1.0, 0.3));
    vec4 albedo = texture(sampler2D(albedoTex, linearSampler), fragTexCoord);
    vec3 emissive = texture(sampler2D(emissiveTex, linearSampler), fragTexCoord).rgb;
    outColor = vec4(albedo.rgb * (0.1 + max(dot(n, l), 0.0)) + emissive, albedo.a);
}
