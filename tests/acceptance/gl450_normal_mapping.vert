// exercises: #version 450 core normal-mapping vertex stage: position/normal/tangent/uv attributes at layout(location = 0..3), Gram-Schmidt re-orthogonalised TBN, transpose(TBN) taking light and view into tangent space, model/view/projection
#version 450 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoords;
layout(location = 3) in vec3 aTangent;

layout(location = 0) out vec3 vFragPos;
layout(location = 1) out vec2 vTexCoords;
layout(location = 2) out vec3 vTangentLightPos;
layout(location = 3) out vec3 vTangentViewPos;
layout(location = 4) out vec3 vTangentFragPos;

uniform mat4 projection;
uniform mat4 view;
uniform mat4 model;
uniform vec3 lightPos;
uniform vec3 viewPos;

void main()
{
    vFragPos = vec3(model * vec4(aPos, 1.0));
    vTexCoords = aTexCoords;
    mat3 normalMatrix = transpose(inverse(mat3(model)));
    vec3 T = normalize(normalMatrix * aTangent);
    vec3 N = normalize(normalMatrix * aNormal);
    T = normalize(T - dot(T, N) * N);
    vec3 B = cross(N, T);
    mat3 TBN = transpose(mat3(T, B, N));
    vTangentLightPos = TBN * lightPos;
    vTangentViewPos = TBN * viewPos;
    vTangentFragPos = TBN * vFragPos;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
