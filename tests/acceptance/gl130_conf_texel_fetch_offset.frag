// exercises: GLSL 1.30 texelFetchOffset on a sampler2D at levels 0 and 1 with constant offsets (+1 texel in x, +1 in y), each compared with texelFetch at the offset coordinate (the same texel), coordinates kept inside the level
#version 130

uniform sampler2D tex;
in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 texel = ivec2(uv * 60.0);                    // 3..57 on a 64x64 level 0
    vec4 a = texelFetchOffset(tex, texel, 0, ivec2(1, 0));
    vec4 b = texelFetch(tex, texel + ivec2(1, 0), 0);
    vec4 c = texelFetchOffset(tex, texel / 2, 1, ivec2(0, 1));
    vec4 d = texelFetch(tex, texel / 2 + ivec2(0, 1), 1);
    vec3 col = a.rgb * 0.5 + c.rgb * 0.5;
    col.r += 4.0 * length(a - b);                      // zero when the offset is applied
    col.g += 4.0 * length(c - d);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
