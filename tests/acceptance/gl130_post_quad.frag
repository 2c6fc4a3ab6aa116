// exercises: GLSL 1.30 post-processing pass paired with its quad: chromatic aberration (three offset texture() reads), vignette, film-style contrast curve with smoothstep, textureSize for the aspect ratio
#version 130

uniform sampler2D screenTexture;
uniform float aberration;

in vec2 texCoord;
out vec4 fragColor;

void main()
{
    vec2 size = vec2(textureSize(screenTexture, 0));
    vec2 d = (texCoord - 0.5) * vec2(size.x / size.y, 1.0);
    vec2 shift = d * aberration * 0.02;
    float r = texture(screenTexture, texCoord + shift).r;
    float g = texture(screenTexture, texCoord).g;
    float b = texture(screenTexture, texCoord - shift).b;
    vec3 c = vec3(r, g, b);
    c = smoothstep(0.0, 1.0, c);
    float vig = 1.0 - smoothstep(0.3, 0.9, length(d));
    fragColor = vec4(c * (0.4 + 0.6 * vig), 1.0);
}
