// exercises: #version 450 core anisotropic GGX (Burley) specular with a tangent frame from tangent/bitangent inputs, inversesqrt, a hemisphere ambient with mix() by the normal's y, clamp-based Fresnel, sqrt
#version 450 core
layout(binding = 0) uniform sampler2D albedoMap;
uniform vec3 lightDir;
uniform vec3 viewDir;
uniform vec2 anisoRoughness;

in vec3 vNormal;
in vec3 vTangent;
in vec2 vUv;
out vec4 FragColor;

const float PI = 3.14159265;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 t = normalize(vTangent - 0.5 + vec3(0.7, 0.0, 0.0));
    t = normalize(t - n * dot(n, t) + vec3(0.0, 0.001, 0.0));
    vec3 b = cross(n, t);
    vec3 l = normalize(lightDir + vec3(0.0, 0.0, 1.5));
    vec3 v = normalize(viewDir + vec3(0.0, 0.0, 1.5));
    vec3 h = (l + v) * inversesqrt(dot(l + v, l + v));
    vec2 a = max(anisoRoughness * anisoRoughness, vec2(0.02));
    float th = dot(t, h) / a.x, bh = dot(b, h) / a.y, nh = dot(n, h);
    float d = 1.0 / (PI * a.x * a.y * (th * th + bh * bh + nh * nh) * (th * th + bh * bh + nh * nh));
    float ndl = max(dot(n, l), 0.0);
    float f = 0.04 + 0.96 * pow(clamp(1.0 - dot(h, v), 0.0, 1.0), 5.0);
    vec3 albedo = texture(albedoMap, vUv).rgb;
    vec3 ambient = mix(vec3(0.1, 0.08, 0.05), vec3(0.2, 0.25, 0.35), n.y * 0.5 + 0.5);
    vec3 c = albedo * (ambient + ndl / PI * 2.0) + vec3(d * f * ndl * 0.05);
    FragColor = vec4(sqrt(c / (1.0 + c)), 1.0);
}
