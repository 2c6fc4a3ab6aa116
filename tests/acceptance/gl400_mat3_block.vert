// exercises: #version 400 core a std140 uniform block holding a mat3 (each column padded to a vec4) between a vec3 and a mat4, normal transform through the block's mat3, position through its mat4
#version 400 core
layout(std140) uniform Object {
    vec3 tint;
    mat3 normalTransform;
    mat4 worldTransform;
    float scale;
};

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

out vec3 vNormal;
out vec3 vTint;

void main()
{
    vNormal = normalTransform * aNormal * 0.5 + 0.5;
    vTint = tint;
    gl_Position = worldTransform * vec4(aPos * (0.8 + scale * 0.2), 1.0);
}
