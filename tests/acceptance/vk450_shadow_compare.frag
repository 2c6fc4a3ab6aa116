// exercises: Vulkan GLSL 4.50 shadow mapping with a separate depth texture2D and comparison sampler combined as sampler2DShadow(tex, samplerShadow), 3x3 PCF in constant loops, light matrix in a set 0 uniform block
#version 450
layout(set = 0, binding = 0) uniform Shadow {
    mat4 lightViewProj;
    vec3 lightDir;
    float bias;
} shadow;

layout(set = 1, binding = 0) uniform texture2D albedoTex;
layout(set = 1, binding = 1) uniform sampler albedoSamp;
layout(set = 1, binding = 2) uniform texture2D shadowTex;
layout(set = 1, binding = 3) uniform samplerShadow shadowSamp;

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUV;

layout(location = 0) out vec4 outColor;

void main() {
    vec4 lp = shadow.lightViewProj * vec4(inWorldPos, 1.0);
    vec3 sc = lp.xyz / lp.w;
    sc.xy = sc.xy * 0.5 + 0.5;
    vec2 texel = 1.0 / vec2(textureSize(sampler2DShadow(shadowTex, shadowSamp), 0));
    float lit = 0.0;
    for (int y = -1; y <= 1; y++)
        for (int x = -1; x <= 1; x++)
            lit += texture(sampler2DShadow(shadowTex, shadowSamp), vec3(sc.xy + vec2(x, y) * texel, sc.z - shadow.bias));
    lit /= 9.0;
    vec3 n = normalize(inNormal);
    vec3 albedo = texture(sampler2D(albedoTex, albedoSamp), inUV).rgb;
    outColor = vec4(albedo * (0.2 + 0.8 * lit * max(dot(n, -normalize(shadow.lightDir)), 0.0)), 1.0);
}
