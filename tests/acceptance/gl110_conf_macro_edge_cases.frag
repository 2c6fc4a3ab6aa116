// exercises: GLSL 1.10 preprocessor edge cases: a self-referential object-like macro defined inside main after the variable it names (#define shade (shade * 0.5): not expanded again inside its own body) and #undef'd again, a function-like macro name used without parentheses (not expanded), a function-like macro with an empty argument list F(), macros whose arguments are other macros' names, a macro redefined identically (allowed), whitespace between # and the directive name
#version 110

uniform sampler2D tex;
varying vec2 uv;

#define SCALE(x) ((x) * 0.8)
#define ZERO() 0.0
#define PICK(a, b) a
#define FIRST uv.x
#define SECOND uv.y
#define SCALE(x) ((x) * 0.8)
#  define SPACED 0.25

float SCALE = 1.5;              // SCALE without ( is a plain identifier

void main()
{
    float shade = uv.y + 0.5;
#define shade (shade * 0.5)
    float s = shade;            // (shade * 0.5)
#undef shade
    vec3 t = texture2D(tex, uv).rgb;
    vec3 col = SCALE(t) + vec3(ZERO(), PICK(FIRST, SECOND) * 0.2, s * 0.3);
    col *= SCALE / 1.5 * (1.0 - SPACED * 0.4);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
