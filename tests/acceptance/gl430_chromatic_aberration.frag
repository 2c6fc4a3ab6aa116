// exercises: #version 430 core chromatic aberration post-process: per-channel radial offsets from the screen centre, three lookups with textureLod, a barrel distortion with dot(), an explicit uniform location
#version 430 core
layout(binding = 0) uniform sampler2D screenTexture;
layout(location = 4) uniform float aberration;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec2 centered = vUv - 0.5;
    float r2 = dot(centered, centered);
    vec2 barrel = centered * (1.0 + 0.15 * r2);
    vec2 dir = barrel * (0.02 + aberration * 0.02);
    float r = textureLod(screenTexture, barrel + 0.5 + dir, 0.0).r;
    float g = textureLod(screenTexture, barrel + 0.5, 0.0).g;
    float b = textureLod(screenTexture, barrel + 0.5 - dir, 0.0).b;
    FragColor = vec4(r, g, b, 1.0);
}
