// exercises: GLSL 1.30 sampler1D transfer function and sampler3D volume lookup: texture(sampler1D, float), textureLod(sampler3D, vec3, lod), textureSize on both
// pending: E0206 sampler1D / sampler3D are not supported: effects sample sampler2D and samplerCube
#version 130

uniform sampler1D transfer;
uniform sampler3D volume;

in vec3 volumeCoord;
out vec4 fragColor;

void main()
{
    float density = textureLod(volume, volumeCoord, 0.0).r;
    vec4 c = texture(transfer, density);
    float slices = float(textureSize(volume, 0).z) / float(textureSize(transfer, 0));
    fragColor = vec4(c.rgb * (0.8 + 0.2 * slices), 1.0);
}
