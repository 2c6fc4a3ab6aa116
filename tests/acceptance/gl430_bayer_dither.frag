// exercises: #version 430 core ordered dithering: a const float[16] Bayer matrix indexed by (ivec2(gl_FragCoord.xy) & 3) (ivec2 & int), y * 4 + x array indexing with an int expression, quantisation to a uniform number of levels with floor()
#version 430 core
layout(binding = 0) uniform sampler2D image;
uniform int levels;

in vec2 vUv;
layout(location = 0) out vec4 FragColor;

const float bayer[16] = float[16](
     0.0,  8.0,  2.0, 10.0,
    12.0,  4.0, 14.0,  6.0,
     3.0, 11.0,  1.0,  9.0,
    15.0,  7.0, 13.0,  5.0);

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy) & 3;
    float threshold = (bayer[p.y * 4 + p.x] + 0.5) / 16.0 - 0.5;
    vec3 c = texture(image, vUv).rgb * 0.7 + vec3(vUv, 0.5) * 0.3;
    float n = float(levels + 2);
    vec3 q = floor(c * n + 0.5 + threshold) / n;
    FragColor = vec4(clamp(q, 0.0, 1.0), 1.0);
}
