#version 300 es
// exercises: ES 3.00 normal mapping with TBN built in the fragment shader, cross, mat3(T,B,N), two sampler2D
precision highp float;

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;
uniform vec3 lightDir;
uniform float normalStrength;

in vec3 vNormal;
in vec4 vTangent; // w = handedness
in vec2 vUv;

out vec4 fragColor;

void main()
{
    vec3 N = normalize(vNormal);
    vec3 T = normalize(vTangent.xyz);
    vec3 B = cross(N, T) * vTangent.w;
    vec3 tn = texture(normalMap, vUv).xyz * 2.0 - 1.0;
    tn.xy *= normalStrength;
    vec3 n = normalize(mat3(T, B, N) * tn);
    float diff = max(dot(n, normalize(-lightDir)), 0.0);
    vec3 base = texture(diffuseMap, vUv).rgb;
    fragColor = vec4(base * (0.15 + diff), 1.0);
}
