#version 150
in vec3 position;
in vec2 texcoord;
out vec2 uv;
void main()
{
    uv = texcoord;
    gl_Position = vec4(position, 1.0);
}
