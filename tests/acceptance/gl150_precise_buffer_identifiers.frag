// exercises: GLSL 1.50 `precise`, `buffer`, `sample` and `patch` as identifiers (keywords from 4.00/4.30), a function named buffer, accumulation-buffer style motion blur with texture()
#version 150

uniform sampler2D current;
uniform sampler2D previous;
uniform float precise; // blend factor

in vec2 uv;
out vec4 fragColor;

vec4 buffer(sampler2D s, vec2 at)
{
    return texture(s, at);
}

void main()
{
    vec4 sample = buffer(current, uv);
    vec4 patch = buffer(previous, uv);
    fragColor = mix(sample, patch, precise);
}
