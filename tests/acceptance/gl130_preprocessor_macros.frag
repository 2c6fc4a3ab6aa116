// exercises: GLSL 1.30 preprocessor: object-like and function-like macros with several parameters, nested macro expansion, #if with arithmetic and defined(), #elif/#else, #ifdef/#ifndef, #undef and redefinition, __VERSION__ in an expression, #line (its number unused), #pragma optimize/debug, #extension all : warn, line continuation in a macro
#version 130
#extension all : warn
#pragma optimize(on)
#pragma debug(off)

#define TAPS 2
#define SQUARE(x) ((x) * (x))
#define CUBE(x) (SQUARE(x) * (x))
#define LERP(a, b, t) ((a) + ((b) - (a)) * (t))
#define SATURATE(x) clamp(x, 0.0, 1.0)
#define VIGNETTE(p, r) SATURATE(1.0 - SQUARE(length(p) / (r)))
#define LONG_SUM(a, b, c) \
    ((a) + \
     (b) + (c))

#if __VERSION__ >= 130 && defined(TAPS) && TAPS * 3 == 6
#define MODE 2
#elif defined(LEGACY)
#define MODE 1
#else
#define MODE 0
#endif

#ifndef GAIN
#define GAIN 0.8
#endif

#ifdef TAPS
#undef TAPS
#define TAPS 4
#endif

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 c = vec3(0.0);
    for (int i = 0; i < TAPS; i++)
        c += texture(image, uv + vec2(float(i) * 0.01, 0.0)).rgb;
    c /= float(TAPS);
#if MODE == 2
    c = LERP(c, vec3(dot(c, vec3(0.333))), 0.3);
#else
    c = vec3(1.0, 0.0, 1.0);
#endif
    float v = VIGNETTE(uv - 0.5, 0.9) * (0.8 + 0.2 * CUBE(uv.y));
#line 200
    float lineTerm = 0.1;
    float ver = float(__VERSION__) / 1300.0;            // 0.1
    c = c * v * GAIN + LONG_SUM(lineTerm, ver, 0.0) * 0.5;
    fragColor = vec4(SATURATE(c), 1.0);
}
