// exercises: GLSL 4.00 per-sample fragment built-ins gl_SampleID, gl_SamplePosition (0.5, 0.5 on a single-sampled target), gl_NumSamples (4.00 with ARB_sample_shading, core 4.00), read-only use in the colour
// pending: E0300 GLSL error: Unknown variable: gl_SamplePosition
#version 400 core

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 pos = gl_SamplePosition;
    float id = float(gl_SampleID);
    fragColor = vec4(uv * 0.8 + pos * 0.2, id * 0.1 + 0.3, 1.0);
}
