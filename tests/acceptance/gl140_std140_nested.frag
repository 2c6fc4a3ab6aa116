// exercises: GLSL 1.40 std140 uniform block holding nested structs with vec3 members and an array of structs sized by a const int, loop over the array, instance name
#version 140

const int MAX_LIGHTS = 3;

struct Attenuation {
    float constant;
    float linear;
    float quadratic;
};

struct PointLight {
    vec3 position;
    vec3 color;
    Attenuation att;
};

layout(std140) uniform Lights {
    PointLight light[MAX_LIGHTS];
    vec3 ambient;
    int count;
} lights;

uniform sampler2D diffuseMap;

in vec3 worldPos;
in vec3 worldNormal;
in vec2 uv;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(worldNormal);
    vec3 c = lights.ambient;
    for (int i = 0; i < MAX_LIGHTS; i++) {
        if (i >= lights.count)
            break;
        vec3 d = lights.light[i].position - worldPos;
        float dist = length(d);
        Attenuation a = lights.light[i].att;
        float k = 1.0 / (a.constant + a.linear * dist + a.quadratic * dist * dist);
        c += lights.light[i].color * max(dot(n, d / dist), 0.0) * k;
    }
    fragColor = vec4(texture(diffuseMap, uv).rgb * c, 1.0);
}
