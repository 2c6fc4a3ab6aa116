// exercises: GLSL 1.10 preprocessor #define object-like and function-like macros, macros with several arguments, nested macro expansion (a macro's body using another macro), a macro argument that is itself a macro call, parenthesisation inside macro bodies, #undef then #define again with another body, a macro expanding to a whole statement, an empty macro, macro names looking like function calls without arguments
#version 110

#define PI 3.14159265
#define TWO_PI (2.0 * PI)
#define SQ(x) ((x) * (x))
#define LERP(a, b, t) ((a) + ((b) - (a)) * (t))
#define RING(p, r) (1.0 - smoothstep(SQ(r) - 0.01, SQ(r) + 0.01, dot(p, p)))
#define ACCUM(dst, v) dst += (v);
#define NOTHING
#define SCALE 0.5
#define HALF(x) ((x) * SCALE)

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec2 p = uv - 0.5;
    vec3 col = vec3(0.0) NOTHING;
    ACCUM(col, texture2D(tex, uv).rgb * 0.5)
    col.r += HALF(RING(p, 0.3));
#undef SCALE
#define SCALE 0.25
    col.g += HALF(RING(p, 0.2)) + LERP(0.0, 0.4, SQ(uv.x));
    col.b += HALF(sin(TWO_PI * uv.y) * 0.5 + 0.5);    // SCALE is 0.25 now
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
