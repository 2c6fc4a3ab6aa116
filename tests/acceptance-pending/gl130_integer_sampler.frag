// exercises: GLSL 1.30 integer samplers: usampler2D material-id texture read with texelFetch (uvec4), isampler2D signed offsets with texture(), palette lookup by the id
// pending: E0206 usampler2D / isampler2D are not supported: effects sample sampler2D and samplerCube
#version 130

uniform usampler2D idMap;
uniform isampler2D offsetMap;
uniform vec3 palette[4];

in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 size = textureSize(idMap, 0);
    uint id = texelFetch(idMap, clamp(ivec2(uv * vec2(size)), ivec2(0), size - 1), 0).r;
    ivec4 o = texture(offsetMap, uv);
    vec3 c = palette[id & 3u] + vec3(o.xyz) * 0.01;
    fragColor = vec4(c + 0.2, 1.0);
}
