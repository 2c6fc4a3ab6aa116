#version 150
in vec3 direction;

uniform samplerCube skybox;

out vec4 fragColor;

void main()
{
    fragColor = vec4(texture(skybox, direction).rgb, 1.0);
}
