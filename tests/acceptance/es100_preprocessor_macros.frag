// exercises: ES 1.00 preprocessor without the GL_ES macro: object and function-like #define with several parameters, nested macro expansion, #undef, #if/#elif/#else/#endif with arithmetic and defined(), #ifdef/#ifndef, __VERSION__, __LINE__ after #line, #pragma optimize/debug, #error in inactive groups
#version 100
#pragma optimize(on)
#pragma debug(off)
precision highp float;

#define PI 3.14159265
#define TWO_PI (2.0 * PI)
#define SATURATE(x) clamp((x), 0.0, 1.0)
#define LERP3(a, b, t) mix((a), (b), (t))
#define QUALITY 2
#define STRIPES 6.0

#if QUALITY >= 3
#define TAPS 8
#elif QUALITY == 2 && defined(STRIPES)
#define TAPS 4
#else
#define TAPS 1
#endif

#ifndef STRIPES
#error STRIPES must be defined
#endif

#define TEMP 1.0
#undef TEMP
#ifdef TEMP
#error TEMP should be undefined
#endif

#if __VERSION__ != 100
#error wrong version
#endif

#line 100
const float kLine = float(__LINE__);   // 100

uniform sampler2D u_tex;
uniform vec3 u_tint;

varying vec2 v_uv;

void main()
{
    vec3 acc = vec3(0.0);
    for (int i = 0; i < TAPS; i++) {
        float a = TWO_PI * float(i) / float(TAPS);
        acc += texture2D(u_tex, v_uv + 0.01 * vec2(cos(a), sin(a))).rgb;
    }
    acc /= float(TAPS);
    float stripe = SATURATE(sin(v_uv.x * STRIPES * PI) * 2.0 + 0.5);
    vec3 c = LERP3(acc, u_tint, stripe * 0.4);
    c *= kLine / 100.0;
    gl_FragColor = vec4(SATURATE(c), 1.0);
}
