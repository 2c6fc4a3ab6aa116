// exercises: per-instance mat4 attribute at layout(location = 3) (occupies 3..6), gl_InstanceID, normal matrix via inverse/transpose
#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec2 aTexCoords;
layout (location = 3) in mat4 aInstanceMatrix;

out vec2 TexCoords;
out vec3 Normal;
out vec3 FragPos;
flat out int instance;

uniform mat4 projection;
uniform mat4 view;

void main()
{
    FragPos = vec3(aInstanceMatrix * vec4(aPos, 1.0));
    Normal = transpose(inverse(mat3(aInstanceMatrix))) * aNormal;
    TexCoords = aTexCoords;
    instance = gl_InstanceID;
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
