// exercises: #version 330 core LearnOpenGL asteroid-field instancing: a mat4 vertex attribute at layout(location = 3) (four consecutive locations, one column each), view/projection uniforms, texture coordinates passed on
#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 2) in vec2 aTexCoords;
layout(location = 3) in mat4 aInstanceMatrix;

out vec2 TexCoords;
out vec3 vColumnSum;

uniform mat4 projection;
uniform mat4 view;

void main()
{
    TexCoords = aTexCoords;
    vColumnSum = (aInstanceMatrix[0].xyz + aInstanceMatrix[1].xyz + aInstanceMatrix[2].xyz + aInstanceMatrix[3].xyz) * 0.25;
    vec4 world = vec4(aPos, 1.0) + vec4(aInstanceMatrix[3].xyz * 0.01, 0.0);
    gl_Position = projection * view * world;
}
