// exercises: GLSL 4.30 textureQueryLevels (the mip count: 7 for a 64x64 texture with a full chain), textureSize at the computed last level (1x1), textureLod at the last level giving the texture's average
#version 430 core

layout(binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

void main()
{
    int levels = textureQueryLevels(tex);
    ivec2 last = textureSize(tex, levels - 1);
    vec3 top = textureLod(tex, uv, float(levels - 1)).rgb;
    vec3 col = texture(tex, uv).rgb * 0.6 + top * 0.2 + vec3(float(levels) / 14.0, float(last.x) * 0.1, float(last.y) * 0.05);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
