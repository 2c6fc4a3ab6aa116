// exercises: GLSL 4.10 interpolation qualifiers on inputs matching the vertex stage: smooth, flat (a uniform-per-face value), noperspective (linear in screen space), centroid, smooth centroid, a flat int, by explicit location
#version 410 core

layout(location = 0) smooth in vec2 vUv;
layout(location = 1) flat in vec3 vFlat;
layout(location = 2) noperspective in float vLinear;
layout(location = 3) centroid in vec2 vCentroid;
layout(location = 4) smooth centroid in float vShade;
layout(location = 5) flat in float vFlatScalar;
layout(location = 6) flat in int vOne;

layout(location = 0) out vec4 fragColor;

void main()
{
    vec3 col = vec3(vUv, vLinear) * 0.5 + vFlat * 0.2 * vFlatScalar * float(vOne);
    col.g += vCentroid.x * 0.2;
    col.b += vShade * 0.3;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
