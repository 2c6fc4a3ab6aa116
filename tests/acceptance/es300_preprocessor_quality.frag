#version 300 es
// exercises: ES 3.00 preprocessor: #define QUALITY, #if/#elif/#else, GL_ES and __VERSION__ predefined macros, #ifdef
#define QUALITY 2
#if defined(GL_ES) && __VERSION__ >= 300
precision highp float;
#else
precision mediump float;
#endif

uniform sampler2D sceneTexture;
uniform vec2 resolution;

in vec2 uv;

out vec4 fragColor;

#if QUALITY >= 2
#define TAPS 8
#elif QUALITY == 1
#define TAPS 4
#else
#define TAPS 1
#endif

void main()
{
    vec2 px = 1.0 / resolution;
    vec3 acc = vec3(0.0);
    for (int i = 0; i < TAPS; ++i) {
        float a = 6.2831853 * float(i) / float(TAPS);
        acc += texture(sceneTexture, uv + vec2(cos(a), sin(a)) * px * 1.5).rgb;
    }
    acc /= float(TAPS);
#ifdef DEBUG_UV
    acc = vec3(uv, 0.0);
#endif
    fragColor = vec4(acc, 1.0);
}
