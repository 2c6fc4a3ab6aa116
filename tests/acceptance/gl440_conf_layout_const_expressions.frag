// exercises: GLSL 4.40 constant expressions in layout qualifiers: location and binding from a const int and from a #define'd arithmetic expression, layout(location = BASE + 1) on an input, several layout qualifiers in one list, duplicated layout identifiers where the last one wins (4.20+)
#version 440 core

#define COLOR_OUT 0
const int BASE = 1;
const int TEX_UNIT = 2 * 1;

layout(location = BASE - 1) in vec2 uv;
layout(location = BASE + 1) in vec3 tint;
layout(location = COLOR_OUT * 4, index = 0) out vec4 fragColor;
layout(binding = 0, binding = TEX_UNIT) uniform sampler2D tex;

void main()
{
    vec3 t = texture(tex, uv).rgb;
    fragColor = vec4(t * 0.6 + tint * 0.4, 1.0);
}
