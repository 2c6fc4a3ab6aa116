// exercises: #version 430 core alpha-tested foliage: all texture() lookups before a discard (sampling stays in uniform control flow), discard below a uniform cutoff with a soft alpha-to-coverage style edge, a translucency term from the back light
#version 430 core
layout(binding = 0) uniform sampler2D leafMap;
layout(binding = 1) uniform sampler2D maskMap;
uniform float cutoff;
uniform vec3 lightDir;

in vec2 vUv;
in vec3 vNormal;
out vec4 FragColor;

void main()
{
    vec3 albedo = texture(leafMap, vUv).rgb;
    float mask = texture(maskMap, vUv * 2.0).g;
    float alpha = smoothstep(0.0, 1.0, mask + vUv.y * 0.5 - 0.25);
    if (alpha < cutoff * 0.3)
        discard;
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 l = normalize(lightDir + vec3(0.0, 0.0, 1.0));
    float front = max(dot(n, l), 0.0);
    float back = max(dot(-n, l), 0.0) * 0.4;
    FragColor = vec4(albedo * (0.3 + front + back * vec3(0.6, 1.0, 0.3)), 1.0);
}
