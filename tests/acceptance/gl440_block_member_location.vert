// exercises: #version 440 core an output interface block with layout(location = 0) on the block and an explicit layout(location = 4) on one member (the others take 0 and 1), an instance name, layout(location) attributes, model/view/projection
#version 440 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

layout(location = 0) out Surface {
    vec3 worldPos;
    vec3 normal;
    layout(location = 4) vec2 uv;
} vs_out;

void main()
{
    vec4 world = model * vec4(aPos, 1.0);
    vs_out.worldPos = world.xyz;
    vs_out.normal = mat3(model) * aNormal;
    vs_out.uv = aUv;
    gl_Position = projection * view * world;
}
