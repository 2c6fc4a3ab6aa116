// exercises: #version 440 core volumetric light scattering (GPU Gems 3 god rays): a radial blur towards the light's screen position in a constant 24-sample loop with textureLod, exposure/decay/density/weight constants, an occlusion pre-pass texture
#version 440 core
layout(binding = 0) uniform sampler2D occlusionTex;
uniform vec2 lightScreenPos;
uniform float exposure;

in vec2 vUv;
out vec4 FragColor;

const int NUM_SAMPLES = 24;
const float density = 0.8;
const float decay = 0.95;
const float weight = 0.08;

void main()
{
    vec2 uv = vUv;
    vec2 delta = (uv - lightScreenPos) * density / float(NUM_SAMPLES);
    float illumination = 1.0;
    vec3 color = textureLod(occlusionTex, uv, 0.0).rgb * 0.4;
    for (int i = 0; i < NUM_SAMPLES; ++i) {
        uv -= delta;
        vec3 s = textureLod(occlusionTex, uv, 0.0).rgb;
        color += s * illumination * weight;
        illumination *= decay;
    }
    FragColor = vec4(color * (0.5 + exposure * 0.5), 1.0);
}
