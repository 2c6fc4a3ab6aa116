// exercises: GLSL 1.30 colour-ramp lookup from a local array of structs built with an array constructor of struct constructors (Stop[4](Stop(...), ...)), smoothstep between neighbouring stops in a constant loop
// pending: E0301 validation failed: Composing expects 4 components but 5 were given (the legalizer pads the struct {float; vec3} and also inserts a padding `0.` argument between the array constructor's elements)
#version 130

struct Stop {
    float at;
    vec3 color;
};

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    Stop stops[4] = Stop[4](Stop(0.0, vec3(0.0, 0.0, 0.2)),
                            Stop(0.35, vec3(0.8, 0.1, 0.3)),
                            Stop(0.7, vec3(1.0, 0.8, 0.2)),
                            Stop(1.0, vec3(1.0)));
    float t = dot(texture(image, uv).rgb, vec3(0.299, 0.587, 0.114));
    vec3 c = stops[0].color;
    for (int i = 1; i < 4; i++)
        c = mix(c, stops[i].color, smoothstep(stops[i - 1].at, stops[i].at, t));
    fragColor = vec4(c, 1.0);
}
