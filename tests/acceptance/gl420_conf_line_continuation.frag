// exercises: GLSL 4.20 line continuation: a backslash-newline splicing a long #define over several lines, a continued function-like macro, a backslash at the end of a // comment continuing the comment onto the next line (4.20+), a continued expression inside main
#version 420 core

layout(binding = 0) uniform sampler2D tex;
in vec2 uv;
out vec4 fragColor;

#define BLEND(a, b, t) \
    mix((a), \
        (b), \
        (t))
#define WEIGHTS vec3(0.2126, \
                     0.7152, \
                     0.0722)
// this comment continues on the next line \
fragColor = vec4(1.0, 0.0, 1.0, 1.0);  this line is part of the comment above
const float GAIN = 0.5 + \
                   0.5;

void main()
{
    vec3 t = texture(tex, uv).rgb;
    float luma = dot(t, WEIGHTS);
    vec3 col = BLEND(t, vec3(luma), uv.x);
    col.b = col.b * 0.5 + \
            uv.y * 0.5;
    fragColor = vec4(col * GAIN, 1.0);
}
