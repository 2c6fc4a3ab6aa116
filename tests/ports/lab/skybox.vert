#version 150
// Lab 3: the skybox follows the camera's rotation only.

in vec3 inPosition;
out vec3 exDirection;

uniform mat4 projMatrix;
uniform mat4 camMatrix;

void main(void)
{
    mat3 rotation = mat3(camMatrix);   // drop the translation: the sky never comes closer
    exDirection = inPosition;
    gl_Position = projMatrix * vec4(rotation * inPosition, 1.0);
}
