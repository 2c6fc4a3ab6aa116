// exercises: #version 450 core linear-blend skinning: a uniform mat4 bones[4] array, four bone weights from a vec4 attribute normalised by their sum, weighted matrix sum, normal transform with mat3()
#version 450 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aWeights;
layout(location = 3) in vec2 aTexCoords;

uniform mat4 bones[4];
uniform mat4 projection;
uniform mat4 view;
uniform mat4 model;

layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec2 vTexCoords;
layout(location = 2) out vec4 vWeights;

void main()
{
    vec4 w = abs(aWeights) + 0.05;
    w /= dot(w, vec4(1.0));
    mat4 skin = bones[0] * w.x + bones[1] * w.y + bones[2] * w.z + bones[3] * w.w;
    vec4 skinned = skin * vec4(aPos, 1.0);
    vNormal = mat3(skin) * aNormal;
    vTexCoords = aTexCoords;
    vWeights = w;
    gl_Position = projection * view * model * skinned;
}
