#version 300 es
// exercises: #version 300 es fragment, precision highp float, texture(), single `out vec4 fragColor;` without location
precision highp float;

uniform sampler2D uTexture;

in vec2 vTexCoord;

out vec4 fragColor;

void main()
{
    fragColor = texture(uTexture, vTexCoord);
}
