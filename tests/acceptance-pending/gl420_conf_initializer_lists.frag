// exercises: GLSL 4.20 initializer lists with braces: a vec3, a mat2 of two column lists, an array, a struct, a nested struct with an array member, an array of structs, all as initialisers of locals and of a const global
// pending: E0301 validation failed: Constant expression [8] is invalid: Composing expects 3 components but 2 were given (nested brace initialiser of a struct holding a struct array); any brace initialiser of a struct fails the same way, even Tone t = { 0.9, vec3(1.0, 0.85, 0.7) }
#version 420 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

struct Stop { float at; vec3 color; };
struct Ramp { Stop stops[3]; float gain; };

const Ramp ramp = { { { 0.0, { 0.1, 0.1, 0.4 } }, { 0.5, { 0.8, 0.3, 0.2 } }, { 1.0, { 1.0, 0.9, 0.5 } } }, 0.9 };

void main()
{
    vec3 base = { 0.05, 0.05, 0.1 };
    mat2 rot = { { 0.8, 0.6 }, { -0.6, 0.8 } };
    float w[3] = { 0.5, 0.3, 0.2 };
    vec2 p = rot * (uv - 0.5) + 0.5;
    float t = clamp(p.x, 0.0, 1.0);
    vec3 c = mix(ramp.stops[0].color, ramp.stops[1].color, smoothstep(ramp.stops[0].at, ramp.stops[1].at, t));
    c = mix(c, ramp.stops[2].color, smoothstep(ramp.stops[1].at, ramp.stops[2].at, t));
    c = c * ramp.gain * (w[0] + w[1] * p.y + w[2]) + base;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
