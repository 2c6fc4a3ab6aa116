// exercises: combined sampler passed as a function parameter named `sampler` (legal in desktop GLSL), texture() inside helper, textureSize
#version 130

uniform sampler2D image;
uniform float sharpness;

in vec2 uv;

out vec4 fragColor;

vec3 fetch(sampler2D sampler, vec2 coord, vec2 offset)
{
    vec2 texel = 1.0 / vec2(textureSize(sampler, 0));
    return texture(sampler, coord + offset * texel).rgb;
}

void main()
{
    vec3 center = fetch(image, uv, vec2(0.0, 0.0));
    vec3 blur = (fetch(image, uv, vec2( 1.0,  0.0)) +
                 fetch(image, uv, vec2(-1.0,  0.0)) +
                 fetch(image, uv, vec2( 0.0,  1.0)) +
                 fetch(image, uv, vec2( 0.0, -1.0))) * 0.25;
    fragColor = vec4(center + (center - blur) * sharpness, 1.0);
}
