// exercises: GLSL 4.30 textureQueryLevels (the mip count of a full chain), textureQueryLod (4.00: the LOD a lookup would use, here of a scaled coordinate), textureSize at a computed level, textureLod at the last level
// pending: E0300 GLSL error: Unknown function 'textureQueryLod'
#version 430 core

layout(binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

void main()
{
    int levels = textureQueryLevels(tex);
    vec2 lod = textureQueryLod(tex, uv * 4.0);
    ivec2 last = textureSize(tex, levels - 1);
    vec3 top = textureLod(tex, uv, float(levels - 1)).rgb;
    vec3 col = texture(tex, uv).rgb * 0.6 + top * 0.2 + vec3(float(levels) / 14.0, clamp(lod.y, 0.0, 4.0) * 0.05, float(last.x) * 0.1);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
