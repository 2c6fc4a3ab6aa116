// exercises: #version 440 core arrays through functions: a function returning float[4], an out float[4] parameter filled by an array constructor then patched, arrays passed by value (a copy), the value of a post-increment (w.y++) and a pre-increment on an array element (++taps[j]), a four-tap kernel from them
#version 440 core
layout(binding = 0) uniform sampler2D image;
uniform float spread;

in vec2 vUv;
out vec4 FragColor;

float[4] gaussian4(float sigma)
{
    float w[4];
    for (int i = 0; i < 4; ++i)
        w[i] = exp(-float(i * i) / (2.0 * sigma * sigma));
    return w;
}

void offsets4(out float o[4], float step)
{
    o = float[4](0.0, 1.0, 2.0, 3.0);
    o[3] = 3.5;
    for (int i = 0; i < 4; ++i)
        o[i] *= step;
}

float total(float w[4])
{
    w[0] *= 0.5;                     // changes the copy only
    return w[0] * 2.0 + (w[1] + w[2] + w[3]) * 2.0;
}

void main()
{
    float w[4] = gaussian4(1.0 + spread);
    float o[4];
    offsets4(o, 1.0 / 64.0);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        sum += w[i] * texture(image, vUv + vec2(o[i], 0.0)).rgb;
        if (i > 0)
            sum += w[i] * texture(image, vUv - vec2(o[i], 0.0)).rgb;
    }
    sum /= total(w);
    vec3 v = vec3(0.2);
    float before = v.y++;            // 0.2, then v.y = 1.2
    float taps[2] = float[2](0.1, 0.3);
    int j = 1;
    float pre = ++taps[j];           // 1.3
    FragColor = vec4(sum * (0.8 + 0.1 * w[0]) + vec3(before, v.y - 1.0, pre - 1.0) * 0.2, 1.0);
}
