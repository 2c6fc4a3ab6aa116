// exercises: GLSL 4.00 textureGather on sampler2D (default red component and an explicit constant component 0..3), textureGatherOffset with a constant offset, textureGatherOffsets with four constant offsets, textureGather on sampler2DShadow with a reference value, the gathered 2x2 footprint averaged
// pending: E0300 GLSL error: Unknown function 'textureGather'
#version 400 core

uniform sampler2D tex;
uniform sampler2DShadow shadowMap;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec4 r = textureGather(tex, uv);
    vec4 g = textureGather(tex, uv, 1);
    vec4 b = textureGather(tex, uv, 2);
    vec4 a = textureGather(tex, uv, 3);
    vec4 ro = textureGatherOffset(tex, uv, ivec2(1, 0));
    vec4 rs = textureGatherOffsets(tex, uv, ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1)), 1);
    vec4 sh = textureGather(shadowMap, uv, 0.5);
    vec3 col = vec3(dot(r, vec4(0.25)), dot(g, vec4(0.25)), dot(b, vec4(0.25))) * 0.6;
    col += vec3(dot(ro, vec4(0.05)), dot(rs, vec4(0.05)), dot(sh, vec4(0.05))) + vec3(a.x * 0.1);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
