// exercises: #version 420 core image load/store: layout(rgba8, binding = 0) readonly uniform image2D and a coherent writeonly image2D, imageLoad, imageStore, ivec2(gl_FragCoord.xy) addressing, memoryBarrier()
// pending: E0206 `image2D` is not supported: effects sample sampler2D and samplerCube
#version 420 core
layout(rgba8, binding = 0) readonly uniform image2D sourceImage;
layout(rgba8, binding = 1) coherent writeonly uniform image2D historyImage;

out vec4 FragColor;

void main()
{
    const ivec2 size = ivec2(64);
    ivec2 p = clamp(ivec2(gl_FragCoord.xy), ivec2(0), size - 1);
    vec4 c = imageLoad(sourceImage, p);
    imageStore(historyImage, p, c * 0.9);
    memoryBarrier();
    FragColor = vec4(c.rgb, 1.0);
}
