// exercises: #version 150 core, interface block with a mat3 TBN member, Gram-Schmidt re-orthogonalisation
#version 150 core

uniform mat4 model;
uniform mat4 viewProjection;

in vec3 aPos;
in vec3 aNormal;
in vec2 aTexCoords;
in vec3 aTangent;
in vec3 aBitangent;

out VS_OUT {
    vec3 FragPos;
    vec2 TexCoords;
    mat3 TBN;
} vs_out;

void main()
{
    vec3 T = normalize(vec3(model * vec4(aTangent,   0.0)));
    vec3 B = normalize(vec3(model * vec4(aBitangent, 0.0)));
    vec3 N = normalize(vec3(model * vec4(aNormal,    0.0)));
    T = normalize(T - dot(T, N) * N);
    if (dot(cross(N, T), B) < 0.0)
        T = -T;

    vs_out.FragPos = vec3(model * vec4(aPos, 1.0));
    vs_out.TexCoords = aTexCoords;
    vs_out.TBN = mat3(T, B, N);
    gl_Position = viewProjection * model * vec4(aPos, 1.0);
}
