#version 150
in vec3 position;

uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec3 direction;

void main()
{
    direction = position;
    vec4 p = viewToClip * worldToView * vec4(position, 1.0);
    gl_Position = p.xyww;
}
