// exercises: skybox vertex shader, translation stripped with mat4(mat3(view)), xyww depth trick
#version 140

uniform mat4 projection;
uniform mat4 view;

in vec3 aPos;

out vec3 texDir;

void main()
{
    texDir = aPos;
    mat4 rotView = mat4(mat3(view));
    vec4 pos = projection * rotView * vec4(aPos, 1.0);
    gl_Position = pos.xyww;
}
