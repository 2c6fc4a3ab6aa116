// exercises: GLSL 1.20 preprocessor details: a function-like macro with no parameters, macro arguments holding parenthesised commas, a macro expanding to another function-like macro's name, forward references between object macros, an identical redefinition, multi-line block comments, #if 0 regions holding text that is not GLSL, __VERSION__ in #if
// pending: E0010 an object-like macro that expands to a function-like macro's name (#define APPLY SUM2, then APPLY(x)) does not pick up the argument list that follows in the source: 'macro expansion' : end of input in macro SUM2
#version 120

#define GAIN() 0.8
#define PICK(a, b) (a)
#define SUM2(v) ((v).x + (v).y)
#define APPLY SUM2
#define BASE_COLOR TINT * 0.5
#define TINT vec3(0.9, 0.7, 0.5)
#define GAIN() 0.8

#if 0
this is not GLSL at all: @ $ ` and an unclosed ( bracket
#error never reached
#endif

#if __VERSION__ >= 120
#define CAN_USE_ARRAYS 1
#else
#define CAN_USE_ARRAYS 0
#endif

/* a block comment
   over several lines
   #define TINT vec3(1.0) -- not a directive inside a comment */

uniform sampler2D tex;

varying vec2 uv;

void main()
{
    vec3 c = texture2D(tex, uv).rgb * GAIN();
    float s = APPLY(PICK(vec2(uv.x, uv.y), (vec2(1.0, 2.0))));
#if CAN_USE_ARRAYS
    float w[2] = float[2](0.3, 0.7);
    c = mix(c, BASE_COLOR, w[0] * s * 0.5);
#endif
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
