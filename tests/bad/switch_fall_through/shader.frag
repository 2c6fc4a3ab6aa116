#version 330 core
uniform int mode;
out vec4 color;
void main()
{
    color = vec4(0.0);
    switch (mode) {
    case 0:
        color.r = 1.0;
    case 1:
        color.g = 1.0;
        break;
    default:
        break;
    }
}
