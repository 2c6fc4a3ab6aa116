// exercises: #version 400 core textureGather (default red and a constant component index), textureGatherOffset, textureGatherOffsets with a const ivec2[4] array, manual bilinear weights from fract(), textureSize
// pending: E0300 GLSL error: Unknown function 'textureGather' (also textureGatherOffset, textureGatherOffsets)
#version 400 core
uniform sampler2D heightMap;

in vec2 vUv;
out vec4 fragColor;

const ivec2 corners[4] = ivec2[4](ivec2(0, 0), ivec2(2, 0), ivec2(0, 2), ivec2(2, 2));

void main()
{
    vec2 size = vec2(textureSize(heightMap, 0));
    vec4 r = textureGather(heightMap, vUv);                          // (i0,j1) (i1,j1) (i1,j0) (i0,j0)
    vec4 g = textureGather(heightMap, vUv, 1);
    vec4 b = textureGatherOffset(heightMap, vUv, ivec2(1, -1), 2);
    vec4 far = textureGatherOffsets(heightMap, vUv, corners);
    vec2 f = fract(vUv * size - 0.5);
    float red = mix(mix(r.w, r.z, f.x), mix(r.x, r.y, f.x), f.y);
    float green = mix(mix(g.w, g.z, f.x), mix(g.x, g.y, f.x), f.y);
    float blue = dot(b, vec4(0.25));
    float spread = dot(far, vec4(0.25));
    fragColor = vec4(red, green, mix(blue, spread, 0.5), 1.0);
}
