#version 150
in vec2 uv;

uniform sampler2D diffuseMap;
uniform sampler2D zMap;

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap, uv) * texture(zMap, uv);
}
