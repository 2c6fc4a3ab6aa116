// exercises: GLSL 1.50 shadow sampler lookups: sampler2DShadow with texture (vec3 coordinate with the reference in z), textureProj (vec4), textureLod, textureOffset, textureGrad and textureProjOffset; samplerCubeShadow with texture (vec4: direction and reference); comparison results averaged into a soft mask
#version 150

uniform sampler2DShadow shadowMap;
uniform samplerCubeShadow cubeShadow;
in vec2 uv;
out vec4 fragColor;

void main()
{
    float ref = 0.3 + 0.4 * uv.y;
    float a = texture(shadowMap, vec3(uv, ref));
    float b = textureProj(shadowMap, vec4(uv * 0.5, ref * 0.5, 0.5));
    float c = textureLod(shadowMap, vec3(uv.yx, ref), 0.0);
    float d = textureOffset(shadowMap, vec3(uv, ref), ivec2(1, -1));
    float e = textureGrad(shadowMap, vec3(uv, ref), vec2(0.01, 0.0), vec2(0.0, 0.01));
    float f = textureProjOffset(shadowMap, vec4(uv, ref, 1.0), ivec2(-2, 0));
    vec3 dir = normalize(vec3(uv * 2.0 - 1.0, 0.8));
    float g = texture(cubeShadow, vec4(dir, ref));
    float lit = (a + b + c + d + e + f) / 6.0;
    vec3 col = vec3(0.15) + vec3(0.7, 0.6, 0.4) * lit + vec3(0.0, 0.0, 0.3) * g;
    fragColor = vec4(col, 1.0);
}
