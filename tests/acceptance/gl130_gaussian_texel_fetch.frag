// exercises: GLSL 1.30 separable Gaussian blur using texelFetch with integer offsets clamped to the texture size, constant weight array, uniform bool choosing the direction
#version 130

const float weights[5] = float[5](0.227027, 0.1945946, 0.1216216, 0.054054, 0.016216);

uniform sampler2D image;
uniform bool horizontal;

in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 size = textureSize(image, 0);
    ivec2 p = ivec2(uv * vec2(size));
    ivec2 dir = horizontal ? ivec2(1, 0) : ivec2(0, 1);
    vec3 c = texelFetch(image, clamp(p, ivec2(0), size - 1), 0).rgb * weights[0];
    for (int i = 1; i < 5; ++i) {
        c += texelFetch(image, clamp(p + dir * i, ivec2(0), size - 1), 0).rgb * weights[i];
        c += texelFetch(image, clamp(p - dir * i, ivec2(0), size - 1), 0).rgb * weights[i];
    }
    fragColor = vec4(c, 1.0);
}
