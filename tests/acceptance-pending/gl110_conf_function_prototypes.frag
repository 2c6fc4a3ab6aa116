// exercises: GLSL 1.10 function prototypes declared before use and defined after main, prototypes with unnamed parameters, an empty parameter list written (void), const in parameters, a call chain through functions defined in reverse order, a function called from a global-free helper
// pending: E0300 GLSL error: Expected Void, Struct or a type, found In (the parameter qualifier order `const in float`); also a prototype with unnamed parameters, vec3 shade(vec3, float);, is not matched to its definition (Unknown function 'shade'), and a function calling one whose prototype comes later fails naga's validation (Function [0] depends on [1], which has not been processed yet)
#version 110

uniform sampler2D tex;
varying vec2 uv;

vec3 shade(vec3, float);
float falloff(const in float d);
float one(void);

void main()
{
    vec3 t = texture2D(tex, uv).rgb;
    float d = length(uv - vec2(0.5));
    gl_FragColor = vec4(shade(t, d) * one(), 1.0);
}

vec3 shade(vec3 c, float d)
{
    return c * falloff(d) + vec3(0.1, 0.05, 0.0);
}

float falloff(const in float d)
{
    return clamp(1.2 - d * 1.5, 0.0, 1.0);
}

float one(void)
{
    return 1.0;
}
