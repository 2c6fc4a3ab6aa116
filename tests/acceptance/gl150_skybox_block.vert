// exercises: #version 150 skybox with an output interface block, mat4(mat3(view)), gl_Position = pos.xyww
#version 150

uniform mat4 projection;
uniform mat4 view;

in vec3 position;

out SkyData {
    vec3 direction;
} sky;

void main()
{
    sky.direction = position;
    vec4 pos = projection * mat4(mat3(view)) * vec4(position, 1.0);
    gl_Position = pos.xyww;
}
