// exercises: ES 1.00 fog selected at compile time with #if FOG_MODE == n / #elif chains: linear, exp and exp2 fog factors side by side, eye-space depth varying, uniform fog colour/density/start/end, #define with expression
#version 100
precision mediump float;

#define FOG_LINEAR 0
#define FOG_EXP 1
#define FOG_EXP2 2
#define FOG_MODE FOG_EXP2
#define LOG2E 1.442695

uniform vec3 u_fogColor;
uniform float u_fogDensity;
uniform float u_fogStart;
uniform float u_fogEnd;
uniform sampler2D u_tex;

varying vec2 v_uv;
varying float v_eyeDepth;

float fogFactor(float z)
{
#if FOG_MODE == FOG_LINEAR
    return clamp((u_fogEnd * 4.0 - z) / (u_fogEnd * 4.0 - u_fogStart), 0.0, 1.0);
#elif FOG_MODE == FOG_EXP
    return clamp(exp2(-u_fogDensity * z * LOG2E), 0.0, 1.0);
#else
    return clamp(exp2(-u_fogDensity * u_fogDensity * z * z * LOG2E), 0.0, 1.0);
#endif
}

void main()
{
    float z = abs(v_eyeDepth) + v_uv.y * 3.0;
    float linearF = clamp((4.0 - z) / 3.0, 0.0, 1.0);
    float f = fogFactor(z);
    vec3 c = texture2D(u_tex, v_uv).rgb;
    vec3 outc = mix(u_fogColor, c, f);
    outc = mix(outc, mix(u_fogColor, c, linearF), 0.25);
    gl_FragColor = vec4(outc, 1.0);
}
