// exercises: GLSL 1.30 Sobel edge detection over a 3x3 neighbourhood with textureOffset and constant offsets (through a macro, since offsets must be constant expressions), luminance with dot, gradient magnitude with length, edge overlay on the image
#version 130

uniform sampler2D image;
uniform float edgeStrength;

in vec2 uv;
out vec4 fragColor;

#define LUM(x, y) dot(textureOffset(image, uv, ivec2(x, y)).rgb, vec3(0.299, 0.587, 0.114))

void main()
{
    float tl = LUM(-1, 1), t = LUM(0, 1), tr = LUM(1, 1);
    float l = LUM(-1, 0), r = LUM(1, 0);
    float bl = LUM(-1, -1), b = LUM(0, -1), br = LUM(1, -1);
    float gx = -tl - 2.0 * l - bl + tr + 2.0 * r + br;
    float gy = -bl - 2.0 * b - br + tl + 2.0 * t + tr;
    float e = length(vec2(gx, gy));
    vec3 c = texture(image, uv).rgb;
    fragColor = vec4(mix(c, vec3(0.0), clamp(e * edgeStrength, 0.0, 1.0)), 1.0);
}
