// exercises: #version 420 core atomic counters: layout(binding = 0, offset = 0) uniform atomic_uint, atomicCounterIncrement, atomicCounter, a fragment-overdraw counter used as a colour ramp
// pending: E0300 GLSL error: Unknown type: atomic_uint
#version 420 core
layout(binding = 0, offset = 0) uniform atomic_uint fragmentCount;
uniform sampler2D baseMap;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    uint order = atomicCounterIncrement(fragmentCount);
    float heat = float(order % 256u) / 255.0;
    FragColor = vec4(mix(texture(baseMap, vUv).rgb, vec3(heat, 0.0, 1.0 - heat), 0.2), 1.0);
}
