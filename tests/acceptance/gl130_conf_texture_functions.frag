// exercises: GLSL 1.30 sampler2D lookup family: texture with and without bias, textureProj with vec3 and vec4 coordinates, textureLod, textureOffset and textureLodOffset with constant ivec2 offsets, texelFetch at an integer texel on levels 0 and 1, textureSize at levels 0 and 1, textureGrad with explicit derivatives, textureProjLod, textureProjOffset, textureGradOffset, textureProjLodOffset, textureProjGrad, textureProjGradOffset; all in uniform control flow
#version 130

uniform sampler2D tex;
in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 size = textureSize(tex, 0);
    ivec2 size1 = textureSize(tex, 1);
    vec4 a = texture(tex, uv);
    vec4 b = texture(tex, uv, 0.5);
    vec4 c = textureProj(tex, vec3(uv * 2.0, 2.0));
    vec4 d = textureProj(tex, vec4(uv, 0.7, 1.0));
    vec4 e = textureLod(tex, uv.yx, 1.0);
    vec4 f = textureOffset(tex, uv, ivec2(2, -1));
    vec4 g = textureLodOffset(tex, uv, 0.0, ivec2(-3, 1));
    ivec2 texel = ivec2(uv * vec2(size));
    vec4 h = texelFetch(tex, texel, 0);
    vec4 i = texelFetch(tex, texel / 2, 1);
    vec4 j = textureGrad(tex, uv, vec2(0.02, 0.0), vec2(0.0, 0.02));
    vec4 k = textureProjLod(tex, vec3(uv, 1.0), 0.0);
    vec4 l = textureProjOffset(tex, vec3(uv, 1.0), ivec2(0, 2));
    vec4 m = textureGradOffset(tex, uv, vec2(0.01, 0.0), vec2(0.0, 0.01), ivec2(1, 1));
    vec4 n = textureProjLodOffset(tex, vec4(uv, 0.0, 1.0), 1.0, ivec2(-1, 0));
    vec4 o = textureProjGrad(tex, vec3(uv * 2.0, 2.0), vec2(0.02, 0.0), vec2(0.0, 0.02));
    vec4 q = textureProjGradOffset(tex, vec3(uv, 1.0), vec2(0.01, 0.0), vec2(0.0, 0.01), ivec2(0, -2));

    vec3 col = (a.rgb + b.rgb + c.rgb + d.rgb) * 0.1 + (e.rgb + f.rgb + g.rgb + h.rgb) * 0.08
             + (i.rgb + j.rgb + k.rgb + l.rgb + m.rgb) * 0.04 + (n.rgb + o.rgb + q.rgb) * 0.04;
    col *= float(size.x) / float(size1.x * 2);       // 1 for a full mip chain
    fragColor = vec4(col, 1.0);
}
