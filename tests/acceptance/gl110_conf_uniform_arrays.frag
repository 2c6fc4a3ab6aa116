// exercises: GLSL 1.10 uniform arrays of float, vec2, vec3, vec4 and int indexed by constants and by loop counters, a uniform mat3 and mat4, a uniform bool, each value folded into the colour
#version 110

uniform float gains[4];
uniform vec2 offsets[3];
uniform vec3 colors[3];
uniform vec4 extras[2];
uniform int counts[2];
uniform mat3 colorMatrix;
uniform bool enabled;
uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec3 acc = vec3(0.0);
    for (int i = 0; i < 3; i++)
        acc += texture2D(tex, uv + (offsets[i] - 0.5) * 0.05).rgb * colors[i] * gains[i];
    acc = colorMatrix * acc;
    acc += extras[0].rgb * 0.1 + extras[1].a * 0.05;
    acc += vec3(float(counts[0] + counts[1]) * 0.03) * gains[3];
    if (!enabled)
        acc = vec3(1.0, 0.0, 1.0);
    gl_FragColor = vec4(clamp(acc * 0.8, 0.0, 1.0), 1.0);
}
