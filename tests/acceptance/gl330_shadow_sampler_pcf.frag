// exercises: GLSL 3.30 shadow mapping with a comparison sampler (sampler2DShadow): texture(shadowMap, vec3) returning the filtered compare result, 5x5 PCF in constant loops, textureProj on sampler2DShadow for the centre tap
#version 330 core
out vec4 FragColor;

in vec3 vNormal;
in vec3 vLightDir;
in vec2 vUv;
in vec4 vShadowCoord;

uniform sampler2D albedo;
uniform sampler2DShadow shadowMap;
uniform float bias;

void main()
{
    vec3 n = normalize(vNormal);
    vec3 l = normalize(vLightDir);
    float slopeBias = bias * tan(acos(clamp(dot(n, l), 0.0, 1.0)));
    vec3 sc = vShadowCoord.xyz / vShadowCoord.w;
    vec2 texel = 1.0 / vec2(textureSize(shadowMap, 0));
    float sum = 0.0;
    for (int y = -2; y <= 2; ++y)
        for (int x = -2; x <= 2; ++x)
            sum += texture(shadowMap, vec3(sc.xy + vec2(x, y) * texel, sc.z - slopeBias));
    float centre = textureProj(shadowMap, vShadowCoord - vec4(0.0, 0.0, slopeBias * vShadowCoord.w, 0.0));
    float lit = mix(sum / 25.0, centre, 0.2);
    vec3 c = texture(albedo, vUv).rgb;
    FragColor = vec4(c * (0.2 + 0.8 * lit * max(dot(n, l), 0.0)), 1.0);
}
