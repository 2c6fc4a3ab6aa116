// The Vulkan-flavoured fragment shader bench/vs-naga.py times: GLSL 450 with layout(set, binding)
// textures and a sampler declared apart, combined at the lookup, and a std140 uniform block with
// an array of light structs. Normal-mapped Blinn-Phong with a gloss map and exponential fog.
#version 450

struct Light {
    vec4 position; // w = 0: directional
    vec3 color;
    float intensity;
};

layout(set = 0, binding = 0, std140) uniform Frame {
    Light lights[2];
    vec3 cameraPos;
    float ambient;
    vec3 fogColor;
    float fogDensity;
    float shininess;
    float normalScale;
} frame;

layout(set = 1, binding = 0) uniform texture2D albedoTex;
layout(set = 1, binding = 1) uniform texture2D normalTex;
layout(set = 1, binding = 2) uniform texture2D glossTex;
layout(set = 1, binding = 3) uniform sampler linearSamp;

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent; // w: handedness
layout(location = 3) in vec2 inUV;

layout(location = 0) out vec4 outColor;

vec3 perturbedNormal() {
    vec3 n = normalize(inNormal);
    vec3 t = normalize(inTangent.xyz - n * dot(n, inTangent.xyz));
    vec3 b = cross(n, t) * inTangent.w;
    vec3 m = texture(sampler2D(normalTex, linearSamp), inUV).xyz * 2.0 - 1.0;
    m.xy *= frame.normalScale;
    return normalize(mat3(t, b, n) * m);
}

void main() {
    vec4 albedo = texture(sampler2D(albedoTex, linearSamp), inUV);
    float gloss = texture(sampler2D(glossTex, linearSamp), inUV).r;
    vec3 n = perturbedNormal();
    vec3 v = normalize(frame.cameraPos - inWorldPos);
    vec3 c = albedo.rgb * frame.ambient;
    for (int i = 0; i < 2; i++) {
        Light li = frame.lights[i];
        vec3 l = li.position.w == 0.0 ? normalize(li.position.xyz)
                                      : normalize(li.position.xyz - inWorldPos);
        float attenuation = li.position.w == 0.0 ? 1.0
                                                 : 1.0 / (1.0 + dot(li.position.xyz - inWorldPos, li.position.xyz - inWorldPos));
        vec3 h = normalize(l + v);
        float diffuse = max(dot(n, l), 0.0);
        float specular = pow(max(dot(n, h), 0.0), frame.shininess) * gloss;
        c += li.color * li.intensity * attenuation * (albedo.rgb * diffuse + vec3(specular));
    }
    float distance = length(frame.cameraPos - inWorldPos);
    float fog = clamp(exp(-frame.fogDensity * distance), 0.0, 1.0);
    outColor = vec4(mix(frame.fogColor, c, fog), albedo.a);
}
