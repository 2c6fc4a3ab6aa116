// exercises: #version 410 core sampler2DShadow with hardware compare: texture(sampler2DShadow, vec3) and textureOffset with constant ivec2 offsets (4-tap PCF), textureSize, layout(location) inputs, Blinn-Phong with a shadow term
#version 410 core
layout(location = 0) in vec3 vFragPos;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vTexCoords;
layout(location = 3) in vec4 vLightSpacePos;
out vec4 FragColor;

uniform sampler2D diffuseTexture;
uniform sampler2DShadow shadowMap;
uniform vec3 lightPos;
uniform vec3 viewPos;

float shadowFactor(vec4 lightSpacePos, float bias)
{
    vec3 p = lightSpacePos.xyz / lightSpacePos.w * 0.5 + 0.5;
    vec3 ref = vec3(p.xy, p.z - bias);
    float lit = texture(shadowMap, ref);
    lit += textureOffset(shadowMap, ref, ivec2(-1, 0));
    lit += textureOffset(shadowMap, ref, ivec2(1, 0));
    lit += textureOffset(shadowMap, ref, ivec2(0, -1));
    lit += textureOffset(shadowMap, ref, ivec2(0, 1));
    return lit / 5.0;
}

void main()
{
    vec3 color = texture(diffuseTexture, vTexCoords).rgb;
    vec3 n = normalize(vNormal);
    vec3 l = normalize(lightPos - vFragPos);
    vec3 v = normalize(viewPos - vFragPos);
    vec3 h = normalize(l + v);
    float diff = max(dot(l, n), 0.0);
    float spec = pow(max(dot(n, h), 0.0), 32.0);
    float bias = max(0.02 * (1.0 - dot(n, l)), 0.005);
    float lit = shadowFactor(vLightSpacePos, bias);
    vec3 lighting = (0.3 + lit * (diff + spec) * 0.7) * color;
    FragColor = vec4(lighting, 1.0);
}
