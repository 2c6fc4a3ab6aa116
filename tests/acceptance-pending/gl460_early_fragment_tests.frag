// exercises: #version 460 core layout(early_fragment_tests) in; a decal blended over a base map, layout(binding) samplers, smoothstep edge fade
// pending: E0301 layout(early_fragment_tests) in: Entry point main at Fragment is invalid: Capability Capabilities(EARLY_DEPTH_TEST) is not supported
#version 460 core
layout(early_fragment_tests) in;

layout(binding = 0) uniform sampler2D baseMap;
layout(binding = 1) uniform sampler2D decalMap;
uniform vec4 decalRect; // xy = centre, zw = half size

in vec2 vUv;
layout(location = 0) out vec4 fragColor;

void main()
{
    vec3 base = texture(baseMap, vUv).rgb;
    vec2 local = (vUv - decalRect.xy) / (decalRect.zw + 0.1) * 0.5 + 0.5;
    vec4 decal = textureLod(decalMap, clamp(local, 0.0, 1.0), 0.0);
    vec2 edge = smoothstep(vec2(0.0), vec2(0.1), local) * smoothstep(vec2(0.0), vec2(0.1), 1.0 - local);
    float a = decal.r * edge.x * edge.y;
    fragColor = vec4(mix(base, decal.gbr, a), 1.0);
}
