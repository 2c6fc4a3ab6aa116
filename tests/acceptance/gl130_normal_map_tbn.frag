// exercises: GLSL 1.30 tangent-space normal mapping, fragment stage: normal from a texture (* 2 - 1) with its strength blended towards +z, Blinn-Phong in tangent space, a diffuse map
#version 130

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;
uniform float bumpiness;

in vec3 tsLight;
in vec3 tsView;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 nt = texture(normalMap, uv).rgb * 2.0 - 1.0;
    vec3 n = normalize(mix(vec3(0.0, 0.0, 1.0), nt, bumpiness) + vec3(0.0, 0.0, 0.5));
    vec3 l = normalize(tsLight);
    vec3 v = normalize(tsView);
    vec3 h = normalize(l + v);
    float d = max(dot(n, l), 0.0);
    float s = pow(max(dot(n, h), 0.0), 32.0);
    vec3 albedo = texture(diffuseMap, uv).rgb;
    fragColor = vec4(albedo * (0.1 + 0.9 * d) + 0.3 * s, 1.0);
}
