#version 300 es
// exercises: ESSL 3.00 fragment side of a parallax-occlusion pair: steep parallax with a constant-bound layer loop and break, textureGrad with the derivatives of the original coordinates (dFdx/dFdy taken before the loop) so no lookup uses implicit LOD in divergent flow, interpolation between the last two layers, tangent-space Lambert
precision highp float;

uniform sampler2D diffuseMap;
uniform sampler2D depthMap;
uniform float heightScale;

in vec3 TangentLightPos;
in vec3 TangentViewPos;
in vec3 TangentFragPos;
in vec2 TexCoords;

out vec4 FragColor;

void main() {
    vec2 dx = dFdx(TexCoords), dy = dFdy(TexCoords);
    vec3 viewDir = normalize(TangentViewPos - TangentFragPos + vec3(0.0, 0.0, 0.01));
    const float numLayers = 16.0;
    float layerDepth = 1.0 / numLayers;
    vec2 P = viewDir.xy / max(viewDir.z, 0.3) * heightScale * 0.04;
    vec2 deltaUv = P / numLayers;
    vec2 uv = TexCoords;
    float current = 0.0;
    float depth = textureGrad(depthMap, uv, dx, dy).r;
    for (int i = 0; i < 16; i++) {
        if (current >= depth) break;
        uv -= deltaUv;
        depth = textureGrad(depthMap, uv, dx, dy).r;
        current += layerDepth;
    }
    vec2 prevUv = uv + deltaUv;
    float after = depth - current;
    float before = textureGrad(depthMap, prevUv, dx, dy).r - current + layerDepth;
    float w = after / min(after - before, -1e-4);
    vec2 finalUv = mix(uv, prevUv, clamp(w, 0.0, 1.0));
    vec3 color = textureGrad(diffuseMap, finalUv, dx, dy).rgb;
    vec3 l = normalize(TangentLightPos - TangentFragPos + vec3(0.0, 0.0, 0.01));
    FragColor = vec4(color * (0.25 + 0.75 * max(l.z, 0.0)), 1.0);
}
