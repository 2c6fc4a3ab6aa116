// exercises: GLSL 1.10 tangent-space normal mapping: normal unpacked from a texture (* 2 - 1), light and view vectors in tangent space from varyings, Blinn-Phong with a gloss value from the diffuse map's alpha
#version 110

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;
uniform float shininess;

varying vec2 texCoord;
varying vec3 lightTS;
varying vec3 viewTS;

void main()
{
    vec3 n = texture2D(normalMap, texCoord).rgb * 2.0 - 1.0;
    n = normalize(n + vec3(0.0, 0.0, 1.5));          // keep it pointing out of the surface
    vec3 l = normalize(lightTS + vec3(0.0, 0.0, 0.6));
    vec3 v = normalize(viewTS + vec3(0.0, 0.0, 0.6));
    vec3 h = normalize(l + v);

    vec4 albedo = texture2D(diffuseMap, texCoord);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), 8.0 + 56.0 * shininess) * albedo.a;
    gl_FragColor = vec4(albedo.rgb * (0.15 + 0.85 * diff) + vec3(0.4 * spec), 1.0);
}
