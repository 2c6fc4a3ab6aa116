#version 150
in vec2 uv;
out vec4 fragColor;
void main()
{
    fragColor = vec4(uv, 0.0, 1.0);
}
