#version 150
in vec2 uv;

uniform sampler3D diffuseMap;

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap, vec3(uv, 0.5));
}
