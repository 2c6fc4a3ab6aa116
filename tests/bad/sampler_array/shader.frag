#version 150
in vec2 uv;

uniform sampler2D diffuseMap[2];

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap[0], uv) * texture(diffuseMap[1], uv);
}
