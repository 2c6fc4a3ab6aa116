#version 150
// ---------------------------------------------------------------------------
// texture.frag -- look the colour up in diffuseMap.
//
// Filtering (set in texture.ron): trilinear, i.e. min = LinearMipmapLinear.
//   When a pixel covers many texels (minification), sampling one texel would
//   alias (shimmer, moire).  The mip chain stores the image pre-filtered at
//   1/2, 1/4, ... resolution; the hardware estimates the pixel's footprint
//   from the screen-space derivatives of uv, picks the level of detail
//   lambda = log2(footprint in texels), filters bilinearly in the two levels
//   nearest to lambda and blends them linearly -- hence "trilinear".
//   Magnification (a texel covers many pixels) uses plain bilinear (Linear).
// ---------------------------------------------------------------------------

in vec2 uv;

uniform sampler2D diffuseMap;

out vec4 fragColor;

void main()
{
    fragColor = texture(diffuseMap, uv);
}
