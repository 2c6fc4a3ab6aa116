// exercises: Vulkan GLSL 4.50 skybox vertex stage: view rotation only (mat4(mat3(view))), z = w trick, layout(set = 0, binding = 0) uniform block with instance name, layout(location) in/out
#version 450
layout(set = 0, binding = 0) uniform Camera {
    mat4 view;
    mat4 projection;
} camera;

layout(location = 0) in vec3 inPosition;
layout(location = 0) out vec3 outDirection;

void main() {
    outDirection = inPosition;
    vec4 p = camera.projection * mat4(mat3(camera.view)) * vec4(inPosition, 1.0);
    gl_Position = p.xyww;
}
