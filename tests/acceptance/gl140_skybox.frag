// exercises: uniform samplerCube sampled with texture(), user out vec4
#version 140

uniform samplerCube skybox;

in vec3 texDir;

out vec4 fragColor;

void main()
{
    fragColor = texture(skybox, texDir);
}
