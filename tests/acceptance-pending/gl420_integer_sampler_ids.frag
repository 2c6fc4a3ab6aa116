// exercises: #version 420 core usampler2D and isampler2D: texelFetch returning uvec4/ivec4 (an object-ID buffer and a signed offset map), integer texel decoding to a false-colour palette
// pending: E0206 `usampler2D` and `isampler2D` are not supported: effects sample sampler2D and samplerCube
#version 420 core
layout(binding = 0) uniform usampler2D objectIds;
layout(binding = 1) uniform isampler2D offsets;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    ivec2 p = ivec2(vUv * vec2(textureSize(objectIds, 0)));
    uint id = texelFetch(objectIds, p, 0).r;
    ivec2 o = texelFetch(offsets, p, 0).xy;
    vec3 c = vec3(float(id % 7u) / 6.0, float(id % 5u) / 4.0, float(abs(o.x + o.y) % 3) / 2.0);
    FragColor = vec4(c, 1.0);
}
