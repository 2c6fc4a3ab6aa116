// exercises: GLSL 1.30 a vector component selected by a variable index (weights[k]) passed as an out argument, written back after the call; a splat-weight decoder
// pending: E0302 the WGSL written for the frag stage does not parse: cannot take the address of a vector component (dynamic vector index as an out argument)
#version 130

uniform sampler2D mask;

in vec2 uv;
out vec4 fragColor;

void decode(vec4 texel, out float strongest)
{
    strongest = max(max(texel.r, texel.g), max(texel.b, texel.a));
}

void main()
{
    vec4 weights = vec4(0.1);
    int k = int(uv.x * 3.0);
    decode(texture(mask, uv), weights[k]);
    fragColor = vec4(weights.rgb + 0.2 * weights.a, 1.0);
}
