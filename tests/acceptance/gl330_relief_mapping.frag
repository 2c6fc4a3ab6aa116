// exercises: GLSL 3.30 relief mapping: a linear search loop that breaks on a depth texture read, then a binary search refining it, texture() after loops whose trip count depends on texture reads (divergent, W0030), layout(location) output
#version 330 core
layout(location = 0) out vec4 fragColor;

in vec2 vTexCoord;
in vec3 vViewTS;   // tangent-space view vector
in vec3 vLightTS;  // tangent-space light vector

uniform sampler2D colorMap;
uniform sampler2D reliefMap; // rgb normal, a depth
uniform float depthScale;

const int LINEAR_STEPS = 16;
const int BINARY_STEPS = 6;

vec2 findIntersection(vec2 uv, vec2 ds)
{
    float size = 1.0 / float(LINEAR_STEPS);
    float depth = 0.0;
    float best = 1.0;
    for (int i = 0; i < LINEAR_STEPS - 1; i++) {
        depth += size;
        float t = texture(reliefMap, uv + ds * depth).a;
        if (depth >= t) {
            best = depth;
            break;
        }
    }
    depth = best - size;
    for (int i = 0; i < BINARY_STEPS; i++) {
        size *= 0.5;
        float t = texture(reliefMap, uv + ds * depth).a;
        if (depth >= t)
            depth -= 2.0 * size;
        depth += size;
    }
    return uv + ds * depth;
}

void main()
{
    vec3 v = normalize(vViewTS);
    vec2 ds = -v.xy * depthScale / v.z;
    vec2 uv = findIntersection(vTexCoord, ds);
    vec3 n = normalize(texture(reliefMap, uv).rgb * 2.0 - 1.0);
    vec3 l = normalize(vLightTS);
    vec3 albedo = texture(colorMap, uv).rgb;
    fragColor = vec4(albedo * (0.15 + max(dot(n, l), 0.0)), 1.0);
}
