#version 150
in vec2 uv;
in float height;
out vec4 color;
uniform sampler2D rock;

void main()
{
    color = vec4(0.0);
    if (height > 0.5) {
        color = texture(rock, uv);
    }
}
