// exercises: Vulkan GLSL 4.50 vertex stage: layout(location) inputs and outputs, a uniform block at set 0 binding 0 with an instance name (kept as written)
#version 450
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 texcoord;
layout(location = 0) out vec2 uv;
layout(set = 0, binding = 0) uniform UBO { mat4 mvp; vec4 tint; float k; } ubo;
void main() { uv = texcoord; gl_Position = ubo.mvp * vec4(position, 1.0); }
