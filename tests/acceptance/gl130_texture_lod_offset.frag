// exercises: GLSL 1.30 explicit-LOD and offset lookups on a sampler2D: textureLod, textureOffset (constant ivec2 offsets), textureLodOffset, texture() with an LOD bias argument, a five-tap cross blur
#version 130

uniform sampler2D image;
uniform float blurLod;

in vec2 texCoord;
out vec4 fragColor;

void main()
{
    vec4 centre = textureLod(image, texCoord, 0.0);
    vec4 cross = textureOffset(image, texCoord, ivec2(1, 0))
               + textureOffset(image, texCoord, ivec2(-1, 0))
               + textureOffset(image, texCoord, ivec2(0, 2))
               + textureOffset(image, texCoord, ivec2(0, -2));
    vec4 blurred = textureLodOffset(image, texCoord, blurLod + 1.0, ivec2(3, -3));
    vec4 biased = texture(image, texCoord, 0.5);
    vec4 c = mix(centre, cross * 0.25, 0.5);
    c = mix(c, blurred, 0.25) * 0.8 + biased * 0.2;
    fragColor = vec4(c.rgb, 1.0);
}
