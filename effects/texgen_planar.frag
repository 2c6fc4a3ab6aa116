#version 150
// ---------------------------------------------------------------------------
// texgen_planar.frag -- sample diffuseMap with the generated coordinates.
//
// The generated uv is not limited to [0, 1]: the sampler uses Repeat, so the
// image tiles once per unit of dot(position, plane).  Derivatives of uv (for
// mip selection) are as well-behaved as with authored coordinates, because
// the mapping is affine.
// ---------------------------------------------------------------------------

in vec2 uv;

uniform sampler2D diffuseMap;

out vec4 fragColor;

void main()
{
    fragColor = vec4(texture(diffuseMap, uv).rgb, 1.0);
}
