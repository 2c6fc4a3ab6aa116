// exercises: GLSL 4.30 a readonly shader storage block with a std430 layout and an unsized array member, .length() of the unsized array, indexing it by a clamped computed index
// pending: E0205 storage buffers are not part of classic effects
#version 430 core

layout(std430, binding = 0) readonly buffer Palette {
    vec4 tint;
    vec4 colors[];
};

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

void main()
{
    int n = colors.length();
    int i = clamp(int(uv.x * float(n)), 0, max(n - 1, 0));
    vec3 c = n > 0 ? colors[i].rgb : vec3(uv, 0.5);
    fragColor = vec4(c * 0.8 + tint.rgb * 0.2, 1.0);
}
