// exercises: GLSL 1.50 pixelation by snapping uv to a cell grid with floor, ordered 4x4 Bayer dithering from a constant int array indexed by gl_FragCoord bits (& 3), colour quantisation
#version 150

const int bayer[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);

uniform sampler2D image;
uniform float cellCount;

in vec2 uv;
out vec4 fragColor;

void main()
{
    float cells = 8.0 + floor(cellCount * 16.0);
    vec2 snapped = (floor(uv * cells) + 0.5) / cells;
    vec3 c = textureLod(image, snapped, 0.0).rgb;
    ivec2 px = ivec2(gl_FragCoord.xy) & 3;
    float threshold = (float(bayer[px.y * 4 + px.x]) + 0.5) / 16.0;
    vec3 q = floor(c * 4.0 + threshold) / 4.0;
    fragColor = vec4(q, 1.0);
}
