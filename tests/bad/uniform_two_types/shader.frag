#version 150
in vec2 uv;

uniform sampler2D diffuseMap;
uniform vec2 scale;

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap, uv * scale);
}
