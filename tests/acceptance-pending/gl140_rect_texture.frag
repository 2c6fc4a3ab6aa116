// exercises: GLSL 1.40 sampler2DRect (unnormalised texel coordinates) for a video-frame post pass: texture(sampler2DRect, vec2) with coordinates scaled by textureSize, texelFetch on the rectangle texture
// pending: E0206 sampler2DRect is not supported: effects sample sampler2D and samplerCube
#version 140

uniform sampler2DRect frame;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 size = vec2(textureSize(frame));
    vec2 p = uv * size;
    vec3 c = texture(frame, p).rgb;
    vec3 n = texelFetch(frame, ivec2(clamp(p + vec2(2.0, 0.0), vec2(0.0), size - 1.0))).rgb;
    fragColor = vec4(mix(c, n, 0.3), 1.0);
}
