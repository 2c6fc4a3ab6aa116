// exercises: #version 430 core the vertex stage of a depth-fog pass: the scene camera's model/view/projection (a perspective w), world position and uv outputs at layout(location)
#version 430 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

layout(location = 0) out vec2 vUv;
layout(location = 1) out vec3 vWorldPos;

void main()
{
    vec4 world = model * vec4(aPos.xy, aPos.z + aUv.x * 0.6 - 0.3, 1.0);
    vWorldPos = world.xyz;
    vUv = aUv;
    gl_Position = projection * view * world;
}
