#version 300 es
// exercises: ESSL 3.00 vertex side of a normal-mapping pair: Gram-Schmidt tangent re-orthogonalisation, bitangent by cross, out mat3 TBN varying (matrix-typed varying), tangent-space light and view positions
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoords;
layout(location = 3) in vec3 aTangent;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 lightPos;
uniform vec3 viewPos;

out mat3 vTBN;
out vec3 vTangentLightPos;
out vec3 vTangentViewPos;
out vec3 vTangentFragPos;
out vec2 vTexCoords;

void main() {
    vec3 fragPos = vec3(model * vec4(aPos, 1.0));
    mat3 normalMatrix = transpose(inverse(mat3(model)));
    vec3 N = normalize(normalMatrix * aNormal);
    vec3 T = normalize(normalMatrix * aTangent);
    T = normalize(T - dot(T, N) * N);
    vec3 B = cross(N, T);
    mat3 TBN = mat3(T, B, N);
    mat3 toTangent = transpose(TBN);
    vTBN = TBN;
    vTangentLightPos = toTangent * lightPos;
    vTangentViewPos = toTangent * viewPos;
    vTangentFragPos = toTangent * fragPos;
    vTexCoords = aTexCoords;
    gl_Position = projection * view * vec4(fragPos, 1.0);
}
