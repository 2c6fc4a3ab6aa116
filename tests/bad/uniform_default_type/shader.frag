#version 150
in vec2 uv;

uniform sampler2D diffuseMap;
uniform vec3 tint;

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap, uv) * vec4(tint, 1.0);
}
