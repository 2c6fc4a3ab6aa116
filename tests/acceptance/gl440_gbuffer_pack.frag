// exercises: #version 440 core a one-target compact G-buffer: spheremap-encoded view normal (xy in [0,1]), packUnorm2x16 of the encoded normal, unpack to verify, albedo and gloss folded into the single vec4 output
#version 440 core
layout(binding = 0) uniform sampler2D albedoMap;
uniform float gloss;

in vec3 vViewNormal;
in vec2 vUv;
layout(location = 0) out vec4 gOut;

vec2 encodeNormal(vec3 n)
{
    float p = sqrt(n.z * 8.0 + 8.0);
    return n.xy / p + 0.5;
}

vec3 decodeNormal(vec2 enc)
{
    vec2 fenc = enc * 4.0 - 2.0;
    float f = dot(fenc, fenc);
    float g = sqrt(1.0 - f / 4.0);
    return vec3(fenc * g, 1.0 - f / 2.0);
}

void main()
{
    vec3 n = normalize(vViewNormal - 0.5 + vec3(0.0, 0.0, 0.8));
    vec2 enc = encodeNormal(n);
    uint word = packUnorm2x16(enc);
    vec3 check = decodeNormal(unpackUnorm2x16(word));
    vec3 albedo = texture(albedoMap, vUv).rgb;
    gOut = vec4(albedo * (0.5 + 0.5 * check.z), enc.x * 0.5 + gloss * 0.5);
}
