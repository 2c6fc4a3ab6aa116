// exercises: #version 410 core shadow-mapping vertex stage: layout(location) inputs and outputs (4.10 separate-shader style), a light-space position from lightSpaceMatrix, model/view/projection
#version 410 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoords;

layout(location = 0) out vec3 vFragPos;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec2 vTexCoords;
layout(location = 3) out vec4 vLightSpacePos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat4 lightSpaceMatrix;

void main()
{
    vFragPos = vec3(model * vec4(aPos, 1.0));
    vNormal = transpose(inverse(mat3(model))) * aNormal;
    vTexCoords = aTexCoords;
    vLightSpacePos = lightSpaceMatrix * vec4(vFragPos, 1.0);
    gl_Position = projection * view * vec4(vFragPos, 1.0);
}
