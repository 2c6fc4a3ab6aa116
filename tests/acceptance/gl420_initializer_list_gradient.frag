// exercises: #version 420 core initializer lists ({ ... }) for a vec3, a mat2 of nested lists, a float array and an array of structs, .length() on arrays, implicit int to float conversion (int / float, vec2(int, int) / float), const function parameters, a gradient ramp from the struct stops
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
    float n = float(taps.length() + stops.length());   // 3 + 2
    vec3 grey = vec3(dot(sum, vec3(0.333)));
    float halfOne = 1 / 2.0;                            // int 1 converted
    FragColor = vec4(mix(sum, grey, 0.2) * grad * (n / 5.0) + halfOne * 0.1, 1.0);
}
