// exercises: #version 130, texture() overload, user `out vec4` fragment output without location
#version 130

uniform sampler2D colorMap;

in vec2 uv;

out vec4 fragColor;

void main()
{
    fragColor = texture(colorMap, uv);
}
