// exercises: GLSL 4.30 the .length() method on arrays (sized explicitly and implied by an initialiser), on vectors and on matrices (the column count) and on a matrix column (its row count), used as constant loop bounds and as values
// pending: E0301 validation failed: Constant [0] 'taps' is invalid: The type is not constructible (a const global array with an implied size, float taps[] = float[](...)); also .length() of a vector or matrix fails validation (Array length of [78] can't be done)
#version 430 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;
layout(binding = 0) uniform sampler2D tex;

const float taps[] = float[](0.1, 0.2, 0.4, 0.2, 0.1);

void main()
{
    vec3 acc = vec3(0.0);
    for (int i = 0; i < taps.length(); i++)
        acc += texture(tex, uv + vec2(float(i - 2) * 0.015, 0.0)).rgb * taps[i];
    vec4 v4 = vec4(uv, 0.5, 1.0);
    mat3x2 m;
    int n = v4.length() + m.length() + m[0].length();     // 4 + 3 + 2
    float s = 0.0;
    for (int i = 0; i < v4.length(); i++)
        s += v4[i];
    vec3 col = acc * 0.8 + vec3(float(n) / 45.0, s * 0.1, float(taps.length()) * 0.02);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
