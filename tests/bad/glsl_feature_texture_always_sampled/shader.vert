#version 150
in vec3 position;
in vec2 texcoord;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec2 uv;

void main()
{
    uv = texcoord;
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
