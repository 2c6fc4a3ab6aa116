// exercises: GLSL 1.10 function prototypes declared before use and defined after main, prototypes naming their parameters, an empty parameter list written (void), const parameters (const without in), every definition after main, each callee declared and defined before its caller
#version 110

uniform sampler2D tex;
varying vec2 uv;

float falloff(const float d);
vec3 shade(vec3 c, float d);
float one(void);

void main()
{
    vec3 t = texture2D(tex, uv).rgb;
    float d = length(uv - vec2(0.5));
    gl_FragColor = vec4(shade(t, d) * one(), 1.0);
}

float falloff(const float d)
{
    return clamp(1.2 - d * 1.5, 0.0, 1.0);
}

vec3 shade(vec3 c, float d)
{
    return c * falloff(d) + vec3(0.1, 0.05, 0.0);
}

float one(void)
{
    return 1.0;
}
