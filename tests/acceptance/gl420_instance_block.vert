// exercises: #version 420 core vertex stage with layout(std140, binding = 0) uniform block with an instance name, an array of mat4 in the block indexed by gl_InstanceID, layout(location) in/out
#version 420 core
const int MAX_INSTANCES = 64;

layout(std140, binding = 0) uniform Instances {
    mat4 viewProjection;
    mat4 model[MAX_INSTANCES];
} inst;

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;

layout(location = 0) out vec3 vWorldPos;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec2 vUv;

void main()
{
    mat4 m = inst.model[gl_InstanceID];
    vec4 world = m * vec4(aPos, 1.0);
    vWorldPos = world.xyz;
    vNormal = mat3(m) * aNormal;
    vUv = aUv;
    gl_Position = inst.viewProjection * world;
}
