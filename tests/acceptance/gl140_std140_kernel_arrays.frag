// exercises: GLSL 1.40 std140 uniform block without an instance name holding scalar and vector arrays (float weights[5] and vec2 offsets[5]: array stride 16 bytes under std140), a vec3 array, an ivec2 and a uint after them, a blur kernel walked over the arrays
#version 140

layout(std140) uniform Kernel {
    float weights[5];
    vec2 offsets[5];
    vec3 tints[2];
    ivec2 kernelSize;
    uint flags;
};

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 c = vec3(0.0);
    float total = 0.0;
    for (int i = 0; i < 5; i++) {
        c += texture(image, uv + (offsets[i] - 0.5) * 0.04).rgb * weights[i];
        total += weights[i];
    }
    c /= max(total, 0.01);
    c *= mix(tints[0], tints[1], uv.x) + 0.3;
    c *= 0.7 + 0.1 * float(kernelSize.x + kernelSize.y) + 0.05 * float(flags & 3u);
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
