// exercises: GLSL 4.30 the .length() method on arrays (a const array with an explicit size and a local array sized by a constructor), used as constant loop bounds and as values
#version 430 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;
layout(binding = 0) uniform sampler2D tex;

const float taps[5] = float[5](0.1, 0.2, 0.4, 0.2, 0.1);

void main()
{
    vec3 acc = vec3(0.0);
    for (int i = 0; i < taps.length(); i++)
        acc += texture(tex, uv + vec2(float(i - 2) * 0.015, 0.0)).rgb * taps[i];
    vec2 offs[3] = vec2[3](vec2(0.0), vec2(0.01, 0.0), vec2(0.0, 0.01));
    for (int i = 0; i < offs.length(); i++)
        acc += texture(tex, uv + offs[i]).rgb * 0.05;
    vec4 v4 = vec4(uv, 0.5, 1.0);
    int n = taps.length() + offs.length() * 2;           // 5 + 6
    float s = 0.0;
    for (int i = 0; i < 4; i++)
        s += v4[i];
    vec3 col = acc * 0.8 + vec3(float(n) / 22.0, s * 0.1, float(taps.length()) * 0.02);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
