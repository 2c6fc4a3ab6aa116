// exercises: #version 330 core variance shadow mapping: two moments from textureLod at level 0, a smooth lit test and Chebyshev's upper bound with a minimum variance, light-bleeding reduction with smoothstep, light-space projection from a varying
#version 330 core
uniform sampler2D momentsMap;
uniform sampler2D albedoMap;
uniform float minVariance;

in vec4 vLightSpacePos;
in vec2 vUv;
out vec4 FragColor;

float chebyshev(vec2 moments, float t)
{
    float p = smoothstep(-0.02, 0.02, moments.x - t);
    float variance = max(moments.y - moments.x * moments.x, 0.004 + minVariance * 0.004);
    float d = t - moments.x;
    float pMax = variance / (variance + d * d);
    pMax = smoothstep(0.2, 1.0, pMax);
    return max(p, pMax);
}

void main()
{
    vec3 p = vLightSpacePos.xyz / (vLightSpacePos.w + 0.5);
    vec2 m = textureLod(momentsMap, p.xy, 0.0).rg;   // a shadow map has no useful mips
    vec2 moments = vec2(m.x, m.x * m.x + m.y * 0.05);
    float lit = chebyshev(moments, p.z * 0.8);
    vec3 albedo = texture(albedoMap, vUv).rgb;
    FragColor = vec4(albedo * (0.3 + 0.7 * lit), 1.0);
}
