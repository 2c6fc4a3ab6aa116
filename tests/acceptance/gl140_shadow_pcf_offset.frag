// exercises: GLSL 1.40 shadow mapping with 3x3 PCF on a sampler2DShadow using textureOffset with constant offsets (unrolled through a macro), a shadow coordinate from the light's projective coordinate divided by w, slope-scaled bias with clamp
#version 140

uniform sampler2DShadow shadowMap;
uniform vec3 lightDir;

in vec4 lightSpacePos;
in vec3 normal;
in vec2 uv;
out vec4 fragColor;

#define TAP(x, y) textureOffset(shadowMap, sc, ivec2(x, y))

void main()
{
    vec4 lp = vec4(lightSpacePos.xyz, 0.6 + 0.4 * lightSpacePos.w);
    vec3 p = lp.xyz / lp.w;
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 l = normalize(lightDir + vec3(0.0, 0.0, 1.0));
    float ndotl = max(dot(n, l), 0.0);
    float bias = clamp(0.005 * (1.0 - ndotl), 0.0005, 0.01);
    vec3 sc = vec3(p.xy, p.z - bias);
    float s = TAP(-1, -1) + TAP(0, -1) + TAP(1, -1)
            + TAP(-1, 0) + TAP(0, 0) + TAP(1, 0)
            + TAP(-1, 1) + TAP(0, 1) + TAP(1, 1);
    s /= 9.0;
    vec3 albedo = vec3(0.8, 0.75, 0.7) * (0.5 + 0.5 * uv.x);
    fragColor = vec4(albedo * (0.2 + 0.8 * ndotl * s), 1.0);
}
