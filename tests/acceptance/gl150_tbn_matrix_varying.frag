// exercises: GLSL 1.50 a matrix-typed fragment input (`in mat3 TBN;`) taking a tangent-space normal to world space, an input vec2 array indexed by constants, a normal map and a detail normal map blended (whiteout blend), Lambert + Blinn
#version 150

uniform sampler2D normalMap;
uniform sampler2D detailNormalMap;
uniform sampler2D diffuseMap;
uniform vec3 lightPos;

in mat3 TBN;
in vec2 texCoords[2];
in vec3 worldPos;
out vec4 fragColor;

void main()
{
    vec3 n1 = texture(normalMap, texCoords[0]).rgb * 2.0 - 1.0;
    vec3 n2 = texture(detailNormalMap, texCoords[1]).rgb * 2.0 - 1.0;
    vec3 nt = normalize(vec3(n1.xy + n2.xy, n1.z * n2.z) * vec3(0.5, 0.5, 1.0) + vec3(0.0, 0.0, 0.8));
    vec3 n = normalize(TBN * nt);
    vec3 l = normalize(lightPos - worldPos + vec3(0.0, 0.0, 1.0));
    vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
    float d = max(dot(n, l), 0.0);
    float s = pow(max(dot(n, h), 0.0), 24.0);
    fragColor = vec4(texture(diffuseMap, texCoords[0]).rgb * (0.15 + 0.85 * d) + 0.25 * s, 1.0);
}
