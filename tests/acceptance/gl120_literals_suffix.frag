// exercises: GLSL 1.20 float literal suffixes (1.0f, 2.5F, .25f, 1e-1f), implicit int-to-float conversion of int literals and int expressions in float contexts (float f = 2; vec3 * int constant; int arguments to float parameters), octal and hex int literals
#version 120

const float GAIN = 0.75f;
const float TENTH = 1e-1f;
const int SIZE = 0x4;           // 4
const float QUARTER = 1 / 4.0;  // int literal converted in a float expression

varying vec3 color;
varying vec2 uv;

float attenuate(float d, float k) { return 1.0 / (1.0 + k * d * d); }

void main()
{
    float two = 2;                               // int literal to float
    vec3 c = color * GAIN + .25f * vec3(uv, 0.5F);
    c *= 1.0 / two + 0.5;                        // 1.0
    float cells = SIZE * 0.25;                   // int const times float
    float a = attenuate(2, TENTH * SIZE);        // int argument to a float parameter
    vec2 g = uv * SIZE;                          // vec2 times int
    c += vec3(fract(g * 0.5) * 0.1, 0.0) * cells;
    gl_FragColor = vec4(c * a + QUARTER * 0.1, 1);
}
