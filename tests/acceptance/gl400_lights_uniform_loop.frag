// exercises: #version 400 core, uniform bool array lightOn[MAX_LIGHTS] gating texture() of a per-light gobo inside a constant loop (uniform control flow), array of structs sized by a const expression, `buffer` and `coherent` as identifiers (keywords only from 4.20/4.30)
#version 400 core
const int MAX_LIGHTS = 2 * 2;

struct Light {
    vec3 position;
    vec3 color;
    float radius;
};

uniform Light lights[MAX_LIGHTS];
uniform bool lightOn[MAX_LIGHTS];
uniform sampler2D gobo;
uniform sampler2D diffuseMap;

in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(Normal);
    vec3 buffer = vec3(0.03);
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (!lightOn[i])
            continue;
        vec3 d = lights[i].position - FragPos;
        float dist = length(d);
        vec3 l = d / dist;
        float coherent = clamp(1.0 - dist / lights[i].radius, 0.0, 1.0);
        vec3 pattern = texture(gobo, l.xz * 0.5 + 0.5).rgb;
        buffer += lights[i].color * pattern * max(dot(n, l), 0.0) * coherent * coherent;
    }
    FragColor = vec4(texture(diffuseMap, TexCoords).rgb * buffer, 1.0);
}
