// exercises: GLSL 3.30 layout(location = 0) on the fragment output, inputs matched to the vertex stage by name, the attribute's implied w = 1 shown in the colour
#version 330 core

in vec2 uv;
in vec3 n;
in float w;

layout(location = 0) out vec4 fragColor;

void main()
{
    vec3 col = vec3(uv, 0.3) * 0.6 + (n * 0.5 + 0.5) * 0.2 + vec3(w * 0.2);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
