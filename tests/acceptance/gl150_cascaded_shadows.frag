// exercises: GLSL 1.50 cascaded shadow maps in a sampler2DArrayShadow: cascade picked from view depth against a uniform float array, texture(sampler2DArrayShadow, vec4(uv, layer, depth)), 2x2 PCF in a constant loop, sampler2DArray for per-cascade debug tint
#version 150

const int CASCADES = 4;

uniform sampler2DArrayShadow shadowCascades;
uniform sampler2DArray cascadeDebug;
uniform mat4 lightViewProj[CASCADES];
uniform float cascadeSplits[CASCADES];
uniform bool showCascades;
uniform vec2 shadowTexel;
uniform sampler2D albedoMap;
uniform vec3 sunDir;

in VS_OUT {
    vec3 worldPos;
    vec3 normal;
    vec2 uv;
    float viewDepth;
} fs_in;

out vec4 fragColor;

void main()
{
    int cascade = 0;
    for (int i = 0; i < CASCADES - 1; i++) {
        if (fs_in.viewDepth >= cascadeSplits[i])
            cascade = i + 1;
    }
    vec4 lp = lightViewProj[cascade] * vec4(fs_in.worldPos, 1.0);
    vec3 sc = lp.xyz / lp.w * 0.5 + 0.5;
    float lit = 0.0;
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 2; x++)
            lit += texture(shadowCascades, vec4(sc.xy + (vec2(x, y) - 0.5) * shadowTexel, float(cascade), sc.z - 0.001));
    lit *= 0.25;

    vec3 n = normalize(fs_in.normal);
    vec3 albedo = texture(albedoMap, fs_in.uv).rgb;
    vec3 c = albedo * (0.2 + 0.8 * lit * max(dot(n, -normalize(sunDir)), 0.0));
    if (showCascades)
        c *= textureLod(cascadeDebug, vec3(0.5, 0.5, float(cascade)), 0.0).rgb;
    fragColor = vec4(c, 1.0);
}
