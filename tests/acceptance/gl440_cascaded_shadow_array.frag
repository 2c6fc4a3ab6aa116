// exercises: #version 440 core cascaded shadow maps in a sampler2DArrayShadow: texture(sampler2DArrayShadow, vec4(uv, layer, depth)) with the cascade chosen by a view depth compared against uniform split distances in a uniform vec4, a blend across the cascade border with smoothstep, a samplerCubeShadow point-light term with texture(samplerCubeShadow, vec4(dir, depth))
#version 440 core
layout(binding = 0) uniform sampler2DArrayShadow cascades;
layout(binding = 1) uniform samplerCubeShadow pointShadow;
layout(binding = 2) uniform sampler2D albedoMap;
uniform vec4 splits;
uniform vec3 lightPos;

in vec3 vWorldPos;
in vec4 vLightSpace;
in vec2 vUv;
in float vViewDepth;
out vec4 FragColor;

float cascadeLit(int layer, vec4 lightSpace)
{
    vec3 p = lightSpace.xyz / lightSpace.w;
    vec2 uv = p.xy * (0.5 + 0.25 * float(layer)) + 0.25;
    return texture(cascades, vec4(uv, float(layer), p.z - 0.01));
}

void main()
{
    float near = cascadeLit(0, vLightSpace);
    float far = cascadeLit(1, vLightSpace);
    float t = smoothstep(splits.x - 0.1, splits.x + 0.1, vViewDepth);
    float sun = mix(near, far, t);
    vec3 toLight = vWorldPos - lightPos * 0.1;
    float point = texture(pointShadow, vec4(normalize(toLight + vec3(0.0, 0.0, 0.5)), 0.6));
    vec3 albedo = texture(albedoMap, vUv).rgb;
    FragColor = vec4(albedo * (0.25 + 0.5 * sun + 0.25 * point), 1.0);
}
