// exercises: only some vertex inputs with layout(location = N), view-space normal via transpose(inverse(mat3(modelView)))
#version 330 core
layout (location = 0) in vec3 position;
in vec3 normal;

out vec3 viewNormal;
out vec3 viewPosition;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    mat4 modelView = view * model;
    vec4 vp = modelView * vec4(position, 1.0);
    viewPosition = vp.xyz;
    viewNormal = transpose(inverse(mat3(modelView))) * normal;
    gl_Position = projection * vp;
}
