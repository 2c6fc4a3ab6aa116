// exercises: GLSL 1.20 preprocessor conditionals: #if with arithmetic (* / % + - << >>), comparisons and logical && || !, bitwise & | ^ ~ in #if, defined(X) and defined X, #ifdef/#ifndef/#elif/#else/#endif nesting, #undef making defined() false, an undefined identifier in #if evaluating as 0 is avoided (every name is defined), __VERSION__ tested in #if
#version 120

#define LEVEL 3
#define FLAGS 0x5
#define USE_TEX

#if (LEVEL * 4 + 2) / 2 == 7 && (LEVEL % 2) == 1 && (1 << LEVEL) == 8 && (32 >> LEVEL) == 4
#define ARITH_OK 1
#else
#define ARITH_OK 0
#endif

#if (FLAGS & 4) && !(FLAGS & 2) && (FLAGS | 2) == 7 && (FLAGS ^ 1) == 4 && (~FLAGS & 1) == 0
#define BITS_OK 1
#else
#define BITS_OK 0
#endif

#undef USE_TEX
#if defined(USE_TEX) || defined USE_TEX
#define TEX_ON 1
#elif __VERSION__ >= 120 && __VERSION__ < 130
#define TEX_ON 2
#else
#define TEX_ON 3
#endif

#ifndef LEVEL
#error LEVEL must be defined
#endif

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec3 col = texture2D(tex, uv).rgb * 0.5;
#ifdef ARITH_OK
#  if ARITH_OK
    col.r += 0.4 * uv.x;
#  else
    col = vec3(1.0, 0.0, 1.0);
#  endif
#endif
#if BITS_OK == 1
    col.g += 0.4 * uv.y;
#endif
#if TEX_ON == 2
    col.b += 0.3;
#endif
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
