#version 150
in vec3 direction;
out vec4 fragColor;
void main()
{
    fragColor = vec4(direction * 0.5 + 0.5, 1.0);
}
