// exercises: uniform initialisers on float/vec3/int/bool (`uniform float x = 1.0;`), vignette + film grain post-process
#version 330 core
out vec4 FragColor;

in vec2 TexCoords;

uniform sampler2D screenTexture;
uniform float vignetteStrength = 0.5;
uniform vec3 tintColor = vec3(1.0, 0.95, 0.85);
uniform int grainSeed = 7;
uniform bool enableGrain = true;
uniform float time;

float hash(vec2 p)
{
    return fract(sin(dot(p, vec2(12.9898, 78.233)) + float(grainSeed)) * 43758.5453);
}

void main()
{
    vec3 color = texture(screenTexture, TexCoords).rgb * tintColor;
    vec2 c = TexCoords - 0.5;
    color *= 1.0 - vignetteStrength * dot(c, c) * 2.0;
    if (enableGrain)
        color += (hash(TexCoords * 1000.0 + time) - 0.5) * 0.05;
    FragColor = vec4(color, 1.0);
}
