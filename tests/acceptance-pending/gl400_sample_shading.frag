// exercises: #version 400 core per-sample shading built-ins gl_SampleID and gl_SamplePosition, a sample-qualified input, gl_NumSamples
// pending: E0300 GLSL error: Unknown variable: gl_SamplePosition (gl_SampleID, gl_NumSamples, a `sample in` input)
#version 400 core
uniform sampler2D baseMap;
sample in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec2 jitter = gl_SamplePosition - 0.5;
    float id = float(gl_SampleID) / float(max(gl_NumSamples, 1));
    vec3 c = textureLod(baseMap, vUv + jitter / 64.0, 0.0).rgb;
    FragColor = vec4(c * (0.8 + 0.2 * id), 1.0);
}
