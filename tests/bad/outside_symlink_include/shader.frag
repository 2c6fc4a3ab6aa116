#version 150
in vec2 uv;
#include "escape/shader.vert"

uniform sampler2D diffuseMap;

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap, uv);
}
