#version 150
in vec2 uv;

uniform sampler2D diffuseMap;

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap, uv);
}
