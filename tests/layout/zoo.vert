#version 130
// The layout zoo's vertex stage: one matrix, and an array of vec4s to reach it by.
in vec3 position;
in vec2 texcoord;
uniform mat4 modelToClip;
out vec2 uv;
void main()
{
    uv = texcoord;
    gl_Position = modelToClip * vec4(position, 1.0);
}
