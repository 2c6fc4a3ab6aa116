#version 410
in vec2 uv;
layout(location = 3) in float shade;
uniform sampler2D diffuseMap;
out vec4 fragColor;
void main() {
    fragColor = texture(diffuseMap, uv) * shade;
}
