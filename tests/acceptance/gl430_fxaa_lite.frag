// exercises: #version 430 core an FXAA-style anti-aliasing pass: luma of the centre and four neighbours with textureOffset, min/max contrast test folded into a smooth blend, an edge direction from luma differences, inversesqrt-free normalisation
#version 430 core
layout(binding = 0) uniform sampler2D sceneTex;

in vec2 vUv;
out vec4 FragColor;

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

void main()
{
    vec2 texel = 1.0 / vec2(textureSize(sceneTex, 0));
    vec3 cM = texture(sceneTex, vUv).rgb;
    float lM = luma(cM);
    float lN = luma(textureOffset(sceneTex, vUv, ivec2(0, 1)).rgb);
    float lS = luma(textureOffset(sceneTex, vUv, ivec2(0, -1)).rgb);
    float lE = luma(textureOffset(sceneTex, vUv, ivec2(1, 0)).rgb);
    float lW = luma(textureOffset(sceneTex, vUv, ivec2(-1, 0)).rgb);
    float lMin = min(lM, min(min(lN, lS), min(lE, lW)));
    float lMax = max(lM, max(max(lN, lS), max(lE, lW)));
    float contrast = lMax - lMin;
    vec2 dir = vec2(-((lN + lS) - 2.0 * lM), (lE + lW) - 2.0 * lM);
    dir /= (abs(dir.x) + abs(dir.y) + 0.05);
    vec3 a = textureLod(sceneTex, vUv + dir * texel * 0.5, 0.0).rgb;
    vec3 b = textureLod(sceneTex, vUv - dir * texel * 0.5, 0.0).rgb;
    float blend = smoothstep(0.05, 0.25, contrast);
    FragColor = vec4(mix(cM, (a + b) * 0.5, blend), 1.0);
}
