#version 150
in vec3 position;
in vec3 normal;
uniform mat4 model;
uniform mat4 viewProjection;
out vec3 n;
void main()
{
    n = mat3(transpose(inverse(model))) * normal;
    gl_Position = viewProjection * model * vec4(position, 1.0);
}
