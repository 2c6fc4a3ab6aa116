#version 150
in vec3 position;
uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;
out vec3 modelPosition;
void main()
{
    modelPosition = position;
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
