// exercises: #version 420 core GLSL 4.20 additions: initializer lists ({ ... }) for vectors, matrices, arrays and structs, swizzles on scalars (x.xxx), .length() on a vector and a matrix, implicit int to float conversion in arithmetic and in function arguments (4.00), const function-parameter qualifier
// pending: E0300 a swizzle on a scalar expression ((dot(...)).xxx, GLSL 4.20): Can't lookup field on this type "xxx"; also E0301 .length() on a vector and a matrix (warm.length(), swirl.length()): Array length of [110] can't be done; the initializer lists compile
#version 420 core
layout(binding = 0) uniform sampler2D baseMap;
uniform float amount;

in vec2 vUv;
out vec4 FragColor;

struct Stop {
    vec3 color;
    float at;
};

float bias(const float x, const float b)
{
    return x / ((1.0 / b - 2.0) * (1.0 - x) + 1.0);
}

void main()
{
    vec3 warm = { 1.0, 0.7, 0.4 };
    mat2 swirl = { { 0.8, 0.2 }, { -0.2, 0.8 } };
    float taps[3] = { 0.25, 0.5, 0.25 };
    Stop stops[2] = { { vec3(0.1, 0.2, 0.5), 0.0 }, { warm, 1.0 } };

    vec2 uv = swirl * (vUv - 0.5) + 0.5;
    vec3 sum = vec3(0.0);
    for (int i = 0; i < taps.length(); ++i)
        sum += taps[i] * texture(baseMap, uv + vec2(i - 1, 0) / 64.0).rgb;
    float t = bias(uv.y, 0.3 + amount * 0.4);
    vec3 grad = mix(stops[0].color, stops[1].color, smoothstep(stops[0].at, stops[1].at, t));
    float n = float(warm.length() + swirl.length());   // 3 + 2
    vec3 grey = (dot(sum, vec3(0.333))).xxx;
    float halfOne = 1 / 2.0;                            // int 1 converted
    FragColor = vec4(mix(sum, grey, 0.2) * grad * (n / 5.0) + halfOne * 0.1, 1.0);
}
