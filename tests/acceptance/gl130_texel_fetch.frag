// exercises: GLSL 1.30 texelFetch and texelFetchOffset on a sampler2D at LOD 0 and 1 (integer texel coordinates kept inside the level with clamp and textureSize), textureSize at two LODs, a nearest-neighbour pixelate
#version 130

uniform sampler2D image;
uniform int pixelSize;

in vec2 texCoord;
out vec4 fragColor;

void main()
{
    ivec2 size0 = textureSize(image, 0);
    ivec2 size1 = textureSize(image, 1);
    ivec2 texel = ivec2(texCoord * vec2(size0));
    ivec2 block = (texel / (pixelSize * 2)) * (pixelSize * 2);
    block = clamp(block, ivec2(0), size0 - 1);
    vec4 a = texelFetch(image, block, 0);
    ivec2 inner = clamp(texel, ivec2(2), size0 - 3);
    vec4 b = texelFetchOffset(image, inner, 0, ivec2(2, -2));
    ivec2 t1 = clamp(ivec2(texCoord * vec2(size1)), ivec2(0), size1 - 1);
    vec4 c = texelFetch(image, t1, 1);
    fragColor = vec4(a.rgb * 0.6 + b.rgb * 0.2 + c.rgb * 0.2, 1.0);
}
