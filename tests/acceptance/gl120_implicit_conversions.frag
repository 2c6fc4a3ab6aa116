// exercises: GLSL 1.20 implicit conversions: int to float in initialisers, assignments, arithmetic and comparisons, ivecN to vecN, int uniform mixed with float, overload resolution through a conversion, ternary with one int and one float arm
#version 120

uniform int bands;        // 1..3 from the application
uniform float softness;

varying vec2 uv;
varying vec3 base;

float quantize(float x, float levels)
{
    return floor(x * levels + 0.5) / levels;
}

void main()
{
    float levels = bands + 2;                        // int expression to float
    ivec3 steps = ivec3(2, 3, 4);
    vec3 stepsF = steps;                             // ivec3 to vec3
    vec3 q = floor(base * stepsF) / stepsF;
    float t = quantize(uv.x, bands + 1);             // int argument, float parameter
    float pick = bands > 1 ? 1 : 0.5;                // int arm converted to float
    vec2 offset = ivec2(1, 2) * 0.05;                // ivec2 times float
    bool wide = uv.y * 3 > bands;                    // int in a float comparison

    vec3 color = mix(base, q, softness) * (0.7 + 0.3 * t) * pick;
    color.rg += offset;
    if (wide)
        color *= 0.9;
    gl_FragColor = vec4(clamp(color, 0.0, 1.0) + 0 * levels, 1);
}
