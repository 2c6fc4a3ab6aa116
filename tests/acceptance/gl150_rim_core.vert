// exercises: #version 150 core vertex stage for rim lighting: model, view, projection uniforms, mat3(model) for normals (no scaling), world-space view vector from a camera position uniform
#version 150 core

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 cameraPos;

in vec3 position;
in vec3 normal;
in vec2 texcoord;

out vec3 worldNormal;
out vec3 toEye;
out vec2 uv;

void main()
{
    vec4 world = model * vec4(position, 1.0);
    worldNormal = mat3(model) * normal;
    toEye = cameraPos - world.xyz;
    uv = texcoord;
    gl_Position = projection * view * world;
}
