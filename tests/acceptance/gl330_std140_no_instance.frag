// exercises: #version 330 core layout(std140) uniform block without an instance name (members used as globals), an array of structs with vec3 members inside the block, a vec3 followed by a float (std140 packing), loose uniforms next to the block
#version 330 core
struct Spot {
    vec3 position;
    float cosCutoff;
    vec3 direction;
    float intensity;
};

layout(std140) uniform SceneLights {
    Spot spots[2];
    vec3 skyColor;
    float skyIntensity;
};

uniform sampler2D diffuseMap;
uniform vec3 baseTint;

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 albedo = texture(diffuseMap, vUv).rgb * (baseTint + 0.3);
    vec3 light = skyColor * skyIntensity + vec3(0.25);
    for (int i = 0; i < 2; ++i) {
        vec3 l = spots[i].position - vWorldPos + vec3(0.0, 0.0, 0.5);
        float d = length(l);
        l /= d;
        float cone = smoothstep(spots[i].cosCutoff, spots[i].cosCutoff + 0.1, dot(-l, normalize(spots[i].direction + vec3(0.0, 0.0, -1.0))));
        light += spots[i].intensity * cone * max(dot(n, l), 0.0) / (1.0 + d * d);
    }
    FragColor = vec4(albedo * light, 1.0);
}
