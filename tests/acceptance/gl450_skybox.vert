// exercises: #version 450 core skybox vertex stage: rotation-only view via mat4(mat3(view)), the pos.xyww trick putting the sky at the far plane, direction out as a cube-map coordinate
#version 450 core
layout(location = 0) in vec3 aPos;
layout(location = 0) out vec3 vTexCoords;

uniform mat4 projection;
uniform mat4 view;

void main()
{
    vTexCoords = aPos + vec3(0.0, 0.0, -1.0);
    vec4 pos = projection * mat4(mat3(view)) * vec4(aPos.xy, -1.0, 1.0);
    gl_Position = pos.xyww;
}
