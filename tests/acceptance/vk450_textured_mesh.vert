// exercises: Vulkan GLSL 4.50 vertex stage: layout(set = 0, binding = 0) uniform block with an instance name (ubo.model/view/proj), layout(location) inputs and outputs, gl_Position with a Vulkan-style Y flip left to the projection
#version 450
layout(set = 0, binding = 0) uniform UBO {
    mat4 model;
    mat4 view;
    mat4 proj;
} ubo;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inTexCoord;

layout(location = 0) out vec3 fragNormal;
layout(location = 1) out vec2 fragTexCoord;
layout(location = 2) out vec3 fragWorldPos;

void main() {
    vec4 world = ubo.model * vec4(inPosition, 1.0);
    fragNormal = mat3(ubo.model) * inNormal;
    fragTexCoord = inTexCoord;
    fragWorldPos = world.xyz;
    gl_Position = ubo.proj * ubo.view * world;
}
