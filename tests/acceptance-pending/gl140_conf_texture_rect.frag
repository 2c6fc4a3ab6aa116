// exercises: GLSL 1.40 sampler2DRect (core in 1.40) with texture at unnormalised texel coordinates, textureSize without a level, textureProj on a rectangle texture
// pending: E0206 `sampler2DRect` is not supported: effects sample sampler2D and samplerCube
#version 140

uniform sampler2DRect rect;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 size = vec2(textureSize(rect));
    vec4 a = texture(rect, uv * size);
    vec4 b = textureProj(rect, vec3(uv * size, 1.0));
    fragColor = vec4(a.rgb * 0.7 + b.rgb * 0.3, 1.0);
}
