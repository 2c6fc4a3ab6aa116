// exercises: preprocessor without a #version line: object-like and function-like #define (with several arguments, nested macros), #undef, #if/#elif/#else with defined() and arithmetic, #ifdef/#ifndef, __LINE__, __VERSION__, __FILE__, #line, #pragma, GL_ES precision guard, comments in directives
#ifdef GL_ES
precision mediump float;
#endif

#define TAPS 3
#define HALF 0.5
#define SQUARE(x) ((x) * (x))
#define LERP(a, b, t) ((a) + ((b) - (a)) * (t))
#define LUMA(c) dot((c), vec3(0.299, 0.587, 0.114))
#define WEIGHTED(c, w) (LUMA(c) * (w))   /* a macro that uses another */

#if defined(TAPS) && TAPS > 2
#define QUALITY 2
#elif defined(TAPS)
#define QUALITY 1
#else
#define QUALITY 0
#endif

#ifndef VIGNETTE
#define VIGNETTE 1
#endif

#define TEMP 42
#undef TEMP
#ifdef TEMP
#error TEMP should be gone
#endif

#pragma optimize(on)

#if __VERSION__ >= 100 && __LINE__ > 10
#define HAS_LINE 1
#endif

uniform vec3 tint;

varying vec2 v_uv;
varying vec3 v_color;

#line 200
void main()
{
    vec3 c = v_color;
#if QUALITY == 2
    c = LERP(c, tint, 0.25);
#elif QUALITY == 1
    c = LERP(c, tint, 0.5);
#endif
#if VIGNETTE
    float d = SQUARE(v_uv.x - HALF) + SQUARE(v_uv.y - HALF);
    c *= 1.0 - d;
#endif
    float lineTerm = float(__LINE__ - 200) / 100.0;   // after #line 200: a small fixed number
    float fileTerm = float(__FILE__) * 0.01;
#ifdef HAS_LINE
    c += vec3(0.05);
#endif
    gl_FragColor = vec4(c * (0.8 + WEIGHTED(c, 0.2)) + vec3(lineTerm, fileTerm, 0.0), 1.0);
}
