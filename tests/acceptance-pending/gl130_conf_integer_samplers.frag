// exercises: GLSL 1.30 integer samplers isampler2D and usampler2D with texelFetch and texture (no filtering), returning ivec4/uvec4, scaled back to a colour
// pending: E0206 `isampler2D` is not supported: effects sample sampler2D and samplerCube
#version 130

uniform isampler2D ids;
uniform usampler2D counts;
in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec4 i = texelFetch(ids, ivec2(uv * 16.0), 0);
    uvec4 u = texture(counts, uv);
    fragColor = vec4(vec3(i.rgb & 255) / 255.0 * 0.5 + vec3(u.rgb & 255u) / 255.0 * 0.5, 1.0);
}
