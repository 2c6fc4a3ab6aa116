#version 150
in vec2 uv;
in vec3 normal;

uniform sampler2D diffuseMap;

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap, uv) * normal.z;
}
