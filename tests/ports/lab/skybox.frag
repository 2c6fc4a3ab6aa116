#version 150

in vec3 exDirection;
out vec4 outColor;

uniform samplerCube skyTex;

void main(void)
{
    outColor = texture(skyTex, exDirection);
}
