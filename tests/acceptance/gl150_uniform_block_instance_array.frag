// exercises: GLSL 1.50 uniform block with an instance name (`uniform Lights {...} lights;`), layout(std140) with an array of vec4 and a struct array member, member access through the instance, a constant loop over the block's array, fall-back ambient so zeroed members stay visible
#version 150

struct SpotLight {
    vec4 position;
    vec4 color;
};

layout(std140) uniform Lights {
    SpotLight spot[2];
    vec4 ambient;
    float intensity;
} lights;

uniform sampler2D diffuseMap;

in vec3 worldPos;
in vec3 worldNormal;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(worldNormal - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 c = lights.ambient.rgb + vec3(0.2);
    for (int i = 0; i < 2; i++) {
        vec3 d = lights.spot[i].position.xyz - worldPos + vec3(0.2, 0.3, 1.0);
        c += lights.spot[i].color.rgb * max(dot(n, normalize(d)), 0.0) * (0.5 + lights.intensity);
    }
    c += 0.4 * max(dot(n, normalize(vec3(0.2, 0.4, 1.0))), 0.0);
    fragColor = vec4(texture(diffuseMap, uv).rgb * c, 1.0);
}
