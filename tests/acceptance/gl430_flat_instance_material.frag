// exercises: #version 430 core flat int/uint inputs indexing a const vec3 palette and testing mask bits, a noperspective screen-space input next to a perspective-correct smooth one, layout(location) matching the vertex stage
#version 430 core
layout(location = 0) flat in int vMaterial;
layout(location = 1) flat in uint vMask;
layout(location = 2) noperspective in vec2 vScreenUv;
layout(location = 3) smooth in vec2 vUv;
layout(location = 0) out vec4 FragColor;

layout(binding = 0) uniform sampler2D albedo;

const vec3 palette[3] = vec3[3](vec3(1.0, 0.6, 0.5), vec3(0.5, 1.0, 0.6), vec3(0.6, 0.5, 1.0));

void main()
{
    vec3 tint = palette[clamp(vMaterial, 0, 2)];
    float marked = (vMask & 4u) != 0u ? 0.1 : 0.0;
    float odd = float(vMask & 1u) * 0.1;
    vec3 base = texture(albedo, vUv).rgb;
    FragColor = vec4(base * tint + vec3(marked, odd, 0.0) + vec3(vScreenUv - vUv, 0.0) * 0.5 + 0.1, 1.0);
}
