// exercises: #version 450 core sampler2DMS with texelFetch(sampler2DMS, ivec2, sample) in a loop over textureSamples(), a manual MSAA resolve with a tone-mapped average
// pending: E0206 `sampler2DMS` is not supported: effects sample sampler2D and samplerCube
#version 450 core
layout(binding = 0) uniform sampler2DMS colorMS;
out vec4 FragColor;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    int n = textureSamples(colorMS);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < n; ++i) {
        vec3 c = texelFetch(colorMS, p, i).rgb;
        sum += c / (1.0 + c);
    }
    sum /= float(max(n, 1));
    FragColor = vec4(sum / max(1.0 - sum, vec3(0.001)), 1.0);
}
