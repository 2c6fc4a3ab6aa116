// exercises: GLSL 1.30 sampler2DShadow lookups texture(vec3), texture with bias, textureProj(vec4), textureLod, textureOffset, textureLodOffset, textureProjOffset (hardware depth comparison), a lit term darkened by their average
#version 130

uniform sampler2DShadow shadowMap;
uniform float bias;

in vec2 uv;
in float depth;
out vec4 fragColor;

void main()
{
    float ref = 0.2 + 0.6 * depth - bias * 0.01;
    vec3 sc = vec3(uv, ref);
    float s = texture(shadowMap, sc);
    s += textureProj(shadowMap, vec4(sc * 0.8, 0.8));
    s += textureLod(shadowMap, sc, 0.0);
    s += textureOffset(shadowMap, sc, ivec2(1, 1));
    s += textureLodOffset(shadowMap, sc, 0.0, ivec2(-1, 0));
    s += textureProjOffset(shadowMap, vec4(sc, 1.0), ivec2(0, -1));
    s /= 6.0;
    vec3 lit = vec3(0.9, 0.85, 0.7) * (0.3 + 0.7 * s);
    fragColor = vec4(lit * (0.6 + 0.4 * uv.y), 1.0);
}
