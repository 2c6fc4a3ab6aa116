// exercises: GLSL 1.30 explicit-gradient and projective-LOD shadow lookups: textureGrad on sampler2DShadow, textureProjLod and textureProjGrad on sampler2DShadow, textureGrad on samplerCubeShadow
#version 130

uniform sampler2DShadow shadowMap;
uniform samplerCubeShadow cubeShadow;

in vec2 uv;
in vec3 dir;
out vec4 fragColor;

void main()
{
    vec3 sc = vec3(uv, 0.5);
    float a = textureGrad(shadowMap, sc, vec2(0.01, 0.0), vec2(0.0, 0.01));
    float b = textureProjLod(shadowMap, vec4(sc, 1.0), 0.0);
    float c = textureProjGrad(shadowMap, vec4(sc * 0.9, 0.9), vec2(0.01, 0.0), vec2(0.0, 0.01));
    vec3 d = dir * 2.0 - 1.0 + vec3(0.0, 0.0, 1.5);
    float e = textureGrad(cubeShadow, vec4(d, 0.4), vec3(0.01, 0.0, 0.0), vec3(0.0, 0.01, 0.0));
    fragColor = vec4(vec3(a + b, c, e) * 0.5 + 0.2, 1.0);
}
