// exercises: GLSL 1.30 hardware shadow compare with sampler2DShadow: textureProj on a vec4 light-space coordinate and texture() with a vec3 in a 4-tap PCF (constant loop), spotlight cone
#version 130

uniform sampler2D diffuseMap;
uniform sampler2DShadow shadowMap;
uniform vec3 spotDir;
uniform float spotCutoff;
uniform vec2 shadowTexel;

in vec2 texCoord;
in vec3 normal;
in vec3 toLight;
in vec4 shadowCoord;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(normal);
    vec3 l = normalize(toLight);
    float cone = smoothstep(spotCutoff, spotCutoff + 0.05, dot(-l, normalize(spotDir)));

    float lit = textureProj(shadowMap, shadowCoord);
    vec3 sc = shadowCoord.xyz / shadowCoord.w;
    float pcf = 0.0;
    for (int i = 0; i < 4; i++) {
        vec2 o = vec2(float(i & 1), float(i >> 1)) - 0.5;
        pcf += texture(shadowMap, vec3(sc.xy + o * shadowTexel, sc.z));
    }
    lit = 0.5 * lit + 0.125 * pcf;

    vec3 albedo = texture(diffuseMap, texCoord).rgb;
    fragColor = vec4(albedo * (0.15 + 0.85 * lit * cone * max(dot(n, l), 0.0)), 1.0);
}
