// exercises: #version 400 core interpolateAtCentroid, interpolateAtSample, interpolateAtOffset on smooth inputs, a centroid-qualified input, a sample-qualified input
// pending: E0300 GLSL error: Unknown function 'interpolateAtCentroid' (also interpolateAtSample, interpolateAtOffset)
#version 400 core
uniform sampler2D diffuseMap;

in vec2 vUv;
centroid in vec3 vColor;
in vec3 vNormal;
out vec4 fragColor;

void main()
{
    vec3 atCentroid = interpolateAtCentroid(vNormal);
    vec3 atSample = interpolateAtSample(vColor, 0);
    vec2 shifted = interpolateAtOffset(vUv, vec2(0.25, 0.25));
    vec3 base = texture(diffuseMap, vUv).rgb;
    vec3 ahead = textureLod(diffuseMap, shifted, 0.0).rgb;
    fragColor = vec4(mix(base, ahead, 0.5) * (0.5 + 0.5 * atCentroid.z) + atSample * 0.2, 1.0);
}
