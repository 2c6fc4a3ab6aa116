// exercises: GLSL 1.30 preprocessor conditionals: #error inside a branch that is not taken, #if with ||, !, <<, % and the ternary-free comparison chain, nested #ifdef/#else, a macro taking no arguments F(), a macro expanding to another macro's name, __FILE__ (source string 0), defined without parentheses
#version 130

#define QUALITY 2
#define FLAGS (1 << 2 | 1)
#define BASE() vec3(0.2, 0.3, 0.4)
#define PICK ALT
#define ALT 0.35

#if QUALITY > 3 || !(FLAGS & 4)
#error "unreachable quality setting"
#endif

#if QUALITY % 2 == 0 && defined QUALITY
#define TAPS 5
#else
#define TAPS 3
#endif

#ifdef FLAGS
#  ifdef NO_SHADOWS
#    define SHADOW 0.0
#  else
#    define SHADOW 0.3
#  endif
#else
#  error "FLAGS must be defined"
#endif

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 c = BASE();
    for (int i = 0; i < TAPS; i++)
        c += texture(image, uv + vec2(0.0, float(i) * 0.008)).rgb / float(TAPS);
    c *= 1.0 - SHADOW * uv.y;
    c += PICK * 0.2 + float(__FILE__) * 0.5;
    fragColor = vec4(clamp(c * 0.7, 0.0, 1.0), 1.0);
}
