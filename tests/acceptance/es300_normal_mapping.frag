#version 300 es
// exercises: ESSL 3.00 fragment side of a normal-mapping pair: in mat3 varying, normal-map unpack, tangent-space Blinn-Phong, world-space normal via the interpolated TBN columns for a hemisphere ambient term
precision highp float;

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;

in mat3 vTBN;
in vec3 vTangentLightPos;
in vec3 vTangentViewPos;
in vec3 vTangentFragPos;
in vec2 vTexCoords;

out vec4 FragColor;

void main() {
    vec3 normal = texture(normalMap, vTexCoords).rgb * 2.0 - 1.0;
    normal = normalize(normal + vec3(0.0, 0.0, 1.0));
    vec3 color = texture(diffuseMap, vTexCoords).rgb;
    vec3 lightDir = normalize(vTangentLightPos - vTangentFragPos + vec3(0.0, 0.0, 0.01));
    vec3 viewDir = normalize(vTangentViewPos - vTangentFragPos + vec3(0.0, 0.0, 0.01));
    float diff = max(dot(lightDir, normal), 0.0);
    float spec = pow(max(dot(normal, normalize(lightDir + viewDir)), 0.0), 32.0);
    vec3 worldN = vTBN * normal;
    float hemi = 0.5 + 0.5 * clamp(worldN.y, -1.0, 1.0);
    FragColor = vec4(color * (0.1 + 0.1 * hemi) + color * diff + vec3(0.2) * spec, 1.0);
}
