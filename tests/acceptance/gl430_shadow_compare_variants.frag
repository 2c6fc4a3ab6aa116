// exercises: #version 430 core sampler2DShadow lookup variants: texture(sampler2DShadow, vec3), textureProj(sampler2DShadow, vec4), textureLod at level 0, textureOffset, textureProjOffset, textureLodOffset, textureGrad, textureGradOffset, textureProjLod, textureProjGrad, all with constant offsets, averaged into a soft shadow term
#version 430 core
layout(binding = 0) uniform sampler2DShadow shadowMap;
layout(binding = 1) uniform sampler2D albedoMap;

in vec4 vShadowCoord;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec4 sc = vec4(vShadowCoord.xy, vShadowCoord.z * 0.8 + 0.1, 1.0);
    vec4 proj = vec4(sc.xyz * 1.25, 1.25);
    vec2 dx = vec2(1.0 / 32.0, 0.0);
    vec2 dy = vec2(0.0, 1.0 / 32.0);
    float s = texture(shadowMap, sc.xyz);
    s += textureProj(shadowMap, proj);
    s += textureLod(shadowMap, sc.xyz, 0.0);
    s += textureOffset(shadowMap, sc.xyz, ivec2(1, 0));
    s += textureProjOffset(shadowMap, proj, ivec2(0, 1));
    s += textureLodOffset(shadowMap, sc.xyz, 0.0, ivec2(-1, 0));
    s += textureGrad(shadowMap, sc.xyz, dx, dy);
    s += textureGradOffset(shadowMap, sc.xyz, dx, dy, ivec2(0, -1));
    s += textureProjLod(shadowMap, proj, 0.0);
    s += textureProjGrad(shadowMap, proj, dx, dy);
    float lit = s / 10.0;
    FragColor = vec4(texture(albedoMap, vUv).rgb * (0.3 + 0.7 * lit), 1.0);
}
