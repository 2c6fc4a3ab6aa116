#version 150
in vec2 uv;

uniform sampler2DShadow diffuseMap;

out vec4 fragColor;

void main()
{
    fragColor = vec4(texture(diffuseMap, vec3(uv, 0.5)));
}
