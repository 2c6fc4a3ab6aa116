// exercises: #version 450 core modf with a float and a vec2 out whole part, splitting texture coordinates into tile index and in-tile position for a tile atlas
// pending: E0300 GLSL error: Unknown function 'modf'
#version 450 core
layout(binding = 0) uniform sampler2D atlas;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec2 tile;
    vec2 local = modf(vUv * 3.0, tile);
    float whole;
    float part = modf(vUv.x * 5.5, whole);
    vec3 c = textureLod(atlas, (local * 0.8 + 0.1) * 0.5 + tile / 6.0, 0.0).rgb;
    FragColor = vec4(c * (0.7 + 0.3 * part) + vec3(whole / 6.0, tile / 3.0) * 0.2, 1.0);
}
