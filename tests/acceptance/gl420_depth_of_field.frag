// exercises: #version 420 core depth of field: circle of confusion from a depth texture and a focus distance, a const vec2[8] Poisson disk scaled by the CoC, textureLod taps in a constant loop, weights by tap CoC
#version 420 core
layout(binding = 0) uniform sampler2D colorTex;
layout(binding = 1) uniform sampler2D depthTex;
uniform float focusDepth;
uniform float aperture;

in vec2 vUv;
out vec4 FragColor;

const vec2 poisson[8] = vec2[8](
    vec2(-0.326, -0.406), vec2(-0.840, -0.074), vec2(-0.696, 0.457), vec2(-0.203, 0.621),
    vec2(0.962, -0.195), vec2(0.473, -0.480), vec2(0.519, 0.767), vec2(0.185, -0.893));

float coc(vec2 uv)
{
    float d = textureLod(depthTex, uv, 0.0).r;
    return clamp(abs(d - focusDepth) * aperture * 4.0, 0.0, 1.0);
}

void main()
{
    float c0 = coc(vUv);
    vec2 radius = c0 * vec2(6.0) / vec2(textureSize(colorTex, 0));
    vec3 sum = textureLod(colorTex, vUv, 0.0).rgb;
    float wsum = 1.0;
    for (int i = 0; i < 8; ++i) {
        vec2 uv = vUv + poisson[i] * radius;
        float w = 0.2 + coc(uv);
        sum += textureLod(colorTex, uv, 0.0).rgb * w;
        wsum += w;
    }
    FragColor = vec4(sum / wsum, 1.0);
}
