// exercises: #version 400 core colour grading through a 16x16x16 LUT stored as a 2D strip (256 x 16): blue picks two neighbouring slices with floor()/ceil(), a mix() between the two textureLod lookups, half-texel insets
#version 400 core
uniform sampler2D sceneTex;
uniform sampler2D lutStrip;
uniform float intensity;

in vec2 vUv;
out vec4 FragColor;

vec3 gradeSlice(vec3 c, float slice)
{
    const float size = 16.0;
    vec2 uv = vec2((slice + clamp(c.r, 0.0, 1.0) * (size - 1.0) / size + 0.5 / size) / size,
                   clamp(c.g, 0.0, 1.0) * (size - 1.0) / size + 0.5 / size);
    return textureLod(lutStrip, uv, 0.0).rgb;
}

void main()
{
    vec3 c = texture(sceneTex, vUv).rgb;
    float b = clamp(c.b, 0.0, 1.0) * 15.0;
    float s0 = floor(b);
    float s1 = min(ceil(b), 15.0);
    vec3 graded = mix(gradeSlice(c, s0), gradeSlice(c, s1), b - s0);
    FragColor = vec4(mix(c, graded, intensity), 1.0);
}
