// exercises: `sample` and `patch` as ordinary identifiers (keywords only from GLSL 4.00), a helper function named sample
#version 150
in vec2 texCoord;
out vec4 outColor;
uniform sampler2D tex;
uniform float patch;
vec4 sample(vec2 uv)
{
    return texture(tex, uv);
}
void main()
{
    vec4 s = sample(texCoord);
    outColor = s * patch;
}
