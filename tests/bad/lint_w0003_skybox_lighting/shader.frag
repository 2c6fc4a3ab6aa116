#version 150
in vec3 direction;

uniform samplerCube skybox;
uniform vec3 lightPosition0;

out vec4 fragColor;

void main()
{
    fragColor = vec4(texture(skybox, direction).rgb * lightPosition0, 1.0);
}
