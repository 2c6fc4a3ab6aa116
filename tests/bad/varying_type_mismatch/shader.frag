#version 150
in vec3 uv;

uniform sampler2D diffuseMap;

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap, uv.xy);
}
