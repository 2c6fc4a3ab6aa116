// exercises: #version 130, samplerCube via texture(), chromatic tint, user out vec4
#version 130

uniform samplerCube cubeMap;
uniform vec3 tint;

in vec3 reflectDir;

out vec4 fragColor;

void main()
{
    fragColor = vec4(texture(cubeMap, reflectDir).rgb * tint, 1.0);
}
