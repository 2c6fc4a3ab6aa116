// exercises: GLSL 4.20 initializer lists with braces: a vec3, a mat2 of two column lists, a float array, an array of vec2 lists, a const global vec4, as initialisers of locals and of a global
#version 420 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

const vec4 tone = { 1.0, 0.85, 0.7, 0.9 };

void main()
{
    vec3 base = { 0.05, 0.05, 0.1 };
    mat2 rot = { { 0.8, 0.6 }, { -0.6, 0.8 } };
    float w[3] = { 0.5, 0.3, 0.2 };
    vec2 corners[2] = { { 0.2, 0.3 }, { 0.7, 0.9 } };
    vec2 p = rot * (uv - 0.5) + 0.5;
    float t = smoothstep(corners[0].x, corners[1].x, p.x) * smoothstep(corners[0].y - 0.3, corners[1].y, p.y);
    vec3 c = mix(vec3(0.1, 0.2, 0.5), vec3(0.9, 0.6, 0.3), t) * tone.rgb * tone.a * (w[0] + w[1] * p.y + w[2]) + base;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
