// exercises: GLSL 4.30 arrays of arrays: float[2][3] declared both ways (float a[2][3] and float[2][3] a), constructors of nested arrays, .length() of each dimension, nested loops indexing a[i][j], an array of arrays of vec3 passed to a function
// pending: E0301 validation failed: Composing expects 3 components but 2 were given (float[2][3](...) constructor)
#version 430 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

float total(float k[2][3])
{
    float s = 0.0;
    for (int i = 0; i < k.length(); i++)
        for (int j = 0; j < k[i].length(); j++)
            s += k[i][j];
    return s;
}

void main()
{
    float a[2][3] = float[2][3](float[3](0.1, 0.2, 0.3), float[3](uv.x, uv.y, 0.4));
    float[2][3] b = a;
    b[1][2] = 0.0;
    vec3 pal[2][2] = vec3[2][2](vec3[2](vec3(0.9, 0.2, 0.1), vec3(0.1, 0.8, 0.2)),
                                vec3[2](vec3(0.2, 0.3, 0.9), vec3(0.8, 0.8, 0.1)));
    int ix = int(uv.x * 2.0);
    int iy = int(uv.y * 2.0);
    vec3 col = pal[ix][iy] * 0.6 + vec3(total(a) * 0.2, total(b) * 0.2, a[1][0] * 0.3);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
