#version 300 es
// exercises: ESSL 3.00 preprocessor: macros that expand to declarations, function-like macros calling macros, __VERSION__ == 300 check, __LINE__ after #line, #if with ||, !, defined and parentheses, GL_ES and GL_FRAGMENT_PRECISION_HIGH in #if expressions, #undef and redefinition, #extension all : warn
#extension all : warn
precision highp float;

#define UNIFORM_VEC3(name) uniform vec3 name
#define SQ(x) ((x) * (x))
#define LEN2(v) (SQ((v).x) + SQ((v).y))
#define GAIN 0.5
#undef GAIN
#define GAIN 0.75

#if !defined(GL_ES) || (__VERSION__ != 300)
#error expected ESSL 3.00
#endif

#if defined(GL_FRAGMENT_PRECISION_HIGH) && GL_FRAGMENT_PRECISION_HIGH == 1
#define HP_OK 1.0
#else
#define HP_OK 0.5
#endif

UNIFORM_VEC3(u_tint);
UNIFORM_VEC3(u_glow);
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

#line 200
const float kLine = float(__LINE__);

void main() {
    vec2 p = v_uv - 0.5;
    float ringValue = smoothstep(0.2, 0.0, abs(sqrt(LEN2(p)) - 0.3));
    vec3 c = texture(u_tex, v_uv).rgb * u_tint * GAIN * 1.3;
    c += u_glow * ringValue * 0.5;
    c *= HP_OK * (kLine / 200.0);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
