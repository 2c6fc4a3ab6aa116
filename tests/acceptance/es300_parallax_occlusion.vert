#version 300 es
// exercises: ESSL 3.00 vertex side of a parallax-occlusion pair: TBN from normal and tangent attributes, transpose(mat3) to move the view and light positions into tangent space, LearnOpenGL names
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoords;
layout(location = 3) in vec3 aTangent;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 lightPos;
uniform vec3 viewPos;

out vec3 TangentLightPos;
out vec3 TangentViewPos;
out vec3 TangentFragPos;
out vec2 TexCoords;

void main() {
    vec3 fragPos = vec3(model * vec4(aPos, 1.0));
    mat3 nm = mat3(model);
    vec3 N = normalize(nm * aNormal);
    vec3 T = normalize(nm * aTangent);
    T = normalize(T - dot(T, N) * N);
    vec3 B = cross(N, T);
    mat3 TBN = transpose(mat3(T, B, N));
    TangentLightPos = TBN * lightPos;
    TangentViewPos = TBN * viewPos;
    TangentFragPos = TBN * fragPos;
    TexCoords = aTexCoords;
    gl_Position = projection * view * vec4(fragPos, 1.0);
}
