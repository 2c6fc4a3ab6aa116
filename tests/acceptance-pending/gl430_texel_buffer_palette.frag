// exercises: #version 430 core samplerBuffer (a buffer texture) read with texelFetch(samplerBuffer, int) as a colour palette, textureSize on a buffer texture
// pending: E0206 `samplerBuffer` is not supported: effects sample sampler2D and samplerCube
#version 430 core
layout(binding = 0) uniform samplerBuffer palette;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    int n = textureSize(palette);
    int index = clamp(int(vUv.x * float(n)), 0, n - 1);
    FragColor = vec4(texelFetch(palette, index).rgb, 1.0);
}
