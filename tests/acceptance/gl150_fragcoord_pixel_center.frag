// exercises: GLSL 1.50 gl_FragCoord redeclared with layout(pixel_center_integer): integer pixel centres, texelFetch of the pixel under the fragment with ivec2(gl_FragCoord.xy), a one-pixel-wide checker from int %
#version 150

layout(pixel_center_integer) in vec4 gl_FragCoord;

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(image, 0);
    vec4 t = texelFetch(image, clamp(pixel, ivec2(0), size - 1), 0);
    int checker = (pixel.x + pixel.y) % 2;
    float frac = gl_FragCoord.x - floor(gl_FragCoord.x);   // 0 with integer centres
    fragColor = vec4(t.rgb * (0.8 + 0.2 * float(checker)) + vec3(frac, 0.0, uv.y * 0.1), 1.0);
}
