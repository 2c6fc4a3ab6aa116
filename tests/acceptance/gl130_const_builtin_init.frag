// exercises: GLSL 1.30 built-in function calls in constant expressions (const float = sin(...), const vec3 = normalize(...), const int from abs/min/max), a const array sized by a constant expression, global const initialisers used in main
#version 130

const float PI = 3.14159265;
const float HALF_SIN = sin(PI / 6.0);                 // 0.5
const vec3 KEY = normalize(vec3(1.0, 2.0, 2.0));      // (1, 2, 2) / 3
const float EDGE = sqrt(0.25) + pow(2.0, -2.0);       // 0.75
const int TAPS = max(abs(-3), min(5, 4));             // 4
const float WEIGHTS[TAPS] = float[TAPS](0.4, 0.3, 0.2, 0.1);
const vec2 DIR = vec2(cos(0.0), exp2(-1.0));          // (1, 0.5)

uniform sampler2D image;

in vec2 uv;
in vec3 normal;
out vec4 fragColor;

void main()
{
    vec3 c = vec3(0.0);
    for (int i = 0; i < TAPS; i++)
        c += texture(image, uv + DIR * float(i) * 0.01).rgb * WEIGHTS[i];
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 1.0));
    float d = max(dot(n, KEY), 0.0);
    c *= HALF_SIN + d * EDGE;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
