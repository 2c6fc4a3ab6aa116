// exercises: #version 440 core enhanced layouts: layout(std140, binding = 1) uniform block with explicit member layout(offset = N) and layout(align = 16), vec3 and float members packed by hand, a const-expression offset
// pending: E0300 GLSL error: Expected Void, Struct or a type, found Layout: layout(offset = N) / layout(align = N) on uniform block members (GLSL 4.40)
#version 440 core
const int BASE = 32;

layout(std140, binding = 1) uniform Surface {
    layout(offset = 0) vec3 tint;
    layout(offset = 12) float gloss;
    layout(offset = 16) vec2 scroll;
    layout(align = 16) vec3 emissive;
    layout(offset = BASE + 16) vec4 fogColor;
};

layout(binding = 0) uniform sampler2D surfaceMap;

in vec2 uv;
in vec3 normal;
out vec4 color;

void main()
{
    vec3 albedo = texture(surfaceMap, uv + scroll * 0.1).rgb;
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.7));
    float spec = pow(max(n.z, 0.0), 8.0 + gloss * 32.0);
    vec3 c = albedo * (0.5 + tint) + vec3(spec) * 0.3 + emissive * 0.2;
    color = vec4(mix(c, fogColor.rgb, fogColor.a * 0.3), 1.0);
}
