// exercises: GLSL 3.30 preprocessor token pasting ## building identifiers (names of uniforms and functions), pasting a number onto a name, ## with a macro argument next to a fixed token, a pasted name then expanded as a macro, variadic-free multi-argument macros
#version 330 core

#define CAT(a, b) a ## b
#define UNIFORM_NAME(n) u_ ## n
#define LAYER(i) layer ## i
#define GAIN_1 0.6
#define GAIN_2 0.3
#define GAIN(i) GAIN_ ## i

uniform sampler2D UNIFORM_NAME(albedo);
uniform float UNIFORM_NAME(mixAmount);
in vec2 uv;
out vec4 fragColor;

vec3 CAT(sample, Albedo)(vec2 p) { return texture(u_albedo, p).rgb; }

void main()
{
    vec3 LAYER(0) = sampleAlbedo(uv);
    vec3 LAYER(1) = vec3(uv, u_mixAmount);
    vec3 col = layer0 * GAIN(1) + layer1 * GAIN(2);
    fragColor = vec4(col, 1.0);
}
