// exercises: #version 110, uniform sampler2D, texture2D, modulate by uniform vec4 tint
#version 110

uniform sampler2D diffuseTexture;
uniform vec4 tint;

varying vec2 vTexCoord;

void main()
{
    vec4 texel = texture2D(diffuseTexture, vTexCoord);
    gl_FragColor = texel * tint;
}
