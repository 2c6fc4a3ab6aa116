// exercises: GLSL 1.30 projective lookups textureProj with vec3 and vec4 coordinates, textureProjOffset, textureProjLod, textureProjLodOffset, textureProjGrad, textureProjGradOffset, a projector decal with q in [0.6, 1.4]
#version 130

uniform sampler2D projected;
uniform sampler2D base;

in vec2 uv;
in vec4 projCoord;
out vec4 fragColor;

void main()
{
    float q = 0.6 + 0.8 * projCoord.w;
    vec3 p3 = vec3(projCoord.xy * q, q);
    vec4 p4 = vec4(projCoord.xy * q, 0.0, q);
    vec4 a = textureProj(projected, p3);
    vec4 b = textureProj(projected, p4);
    vec4 c = textureProjOffset(projected, p3, ivec2(2, 1));
    vec4 d = textureProjLod(projected, p4, 1.0);
    vec4 e = textureProjLodOffset(projected, p3, 2.0, ivec2(-1, 3));
    vec4 f = textureProjGrad(projected, p3, vec2(0.02, 0.0), vec2(0.0, 0.02));
    vec4 g = textureProjGradOffset(projected, p4, vec2(0.01, 0.0), vec2(0.0, 0.03), ivec2(1, -1));
    vec4 decal = (a + b + c + d + e + f + g) / 7.0;
    vec4 baseColor = texture(base, uv);
    fragColor = vec4(mix(baseColor.rgb, decal.rgb, 0.6), 1.0);
}
