// exercises: GLSL 3.30 std140 uniform block with an instance name holding an array of structs with vec3 members (DirLight / SpotLight), a nested struct as the first member of its parent, int count, loops bounded by const int
#version 330 core
const int MAX_SPOTS = 4;

struct Falloff {
    float inner;
    float outer;
};

struct SpotLight {
    Falloff cone;
    vec3 position;
    vec3 direction;
    vec3 color;
};

struct DirLight {
    vec3 direction;
    vec3 color;
};

layout(std140) uniform Scene {
    DirLight sun;
    SpotLight spots[MAX_SPOTS];
    vec3 ambient;
    int spotCount;
} scene;

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
out vec4 fragColor;

uniform sampler2D albedoMap;

void main()
{
    vec3 n = normalize(vNormal);
    vec3 c = scene.ambient + scene.sun.color * max(dot(n, -normalize(scene.sun.direction)), 0.0);
    for (int i = 0; i < MAX_SPOTS; i++) {
        if (i >= scene.spotCount)
            break;
        vec3 l = normalize(scene.spots[i].position - vWorldPos);
        float theta = dot(l, -normalize(scene.spots[i].direction));
        float k = clamp((theta - scene.spots[i].cone.outer) / (scene.spots[i].cone.inner - scene.spots[i].cone.outer), 0.0, 1.0);
        c += scene.spots[i].color * max(dot(n, l), 0.0) * k;
    }
    fragColor = vec4(texture(albedoMap, vUv).rgb * c, 1.0);
}
