#version 150
in vec2 uv;

uniform sampler2D diffuseMap;

out vec4 fragColor;
#include "common.glsl"

void main()
{
    fragColor = tint(texture(diffuseMap, uv));
}
