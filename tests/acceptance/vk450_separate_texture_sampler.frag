// exercises: Vulkan GLSL 4.50: layout(set, binding) texture2D and sampler declared apart, sampler2D(tex, samp) at the lookup, a uniform block with an instance name and its own binding, layout(location) in/out
#version 450
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
layout(set = 1, binding = 0) uniform texture2D tex;
layout(set = 1, binding = 1) uniform sampler samp;
layout(set = 0, binding = 0) uniform UBO { vec4 tint; float k; } ubo;
void main() { color = texture(sampler2D(tex, samp), uv) * ubo.tint * ubo.k; }
