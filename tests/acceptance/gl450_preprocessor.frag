// exercises: #version 450 core preprocessor: object-like and function-like #define (multi-line with \), #undef, #if/#elif/#else with defined() and arithmetic, #ifdef/#ifndef, __VERSION__, __LINE__, #line, #pragma, #error inside an inactive branch, macros expanding to other macros
#version 450 core
#pragma optimize(on)
#define TAPS 3
#define WEIGHT(i) (1.0 / float(TAPS) * (1.0 + 0.0 * float(i)))
#define LUMA(c) dot((c), vec3(0.2126, 0.7152, 0.0722))
#define SATURATE(x) \
    clamp((x), 0.0, 1.0)
#define QUALITY 2

#if QUALITY > 2
  #define STEP 0.5
#elif defined(TAPS) && TAPS == 3
  #define STEP 1.0
#else
  #error "no quality level"
#endif

#ifndef STEP
  #error "STEP must be defined"
#endif

#if __VERSION__ >= 450
  #define MODERN 1
#endif

#define TEMP 42
#undef TEMP

uniform sampler2D sceneTex;
in vec2 vUv;
out vec4 FragColor;

#line 100
void main()
{
    vec3 sum = vec3(0.0);
    for (int i = 0; i < TAPS; ++i)
        sum += WEIGHT(i) * textureLod(sceneTex, vUv + vec2(float(i - 1) * STEP / 64.0, 0.0), 0.0).rgb;
    float l = SATURATE(LUMA(sum) * 1.2);
#ifdef TEMP
    l = 0.0;
#endif
#ifdef MODERN
    float line = float(__LINE__) / 200.0;   // 110: #line 100 numbers the next line 100
#else
    float line = 0.0;
#endif
    FragColor = vec4(mix(sum, vec3(l), 0.3), line);
}
