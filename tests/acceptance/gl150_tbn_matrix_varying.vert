// exercises: GLSL 1.50 a matrix-typed vertex output (`out mat3 TBN;`, three varying locations) built from the normal and tangent attributes with cross(), a loose `out vec2` array (texCoords[2]) for two texture layers
#version 150

uniform mat4 model;
uniform mat4 viewProjection;

in vec3 position;
in vec3 normal;
in vec4 tangent;
in vec2 texcoord;

out mat3 TBN;
out vec2 texCoords[2];
out vec3 worldPos;

void main()
{
    vec3 n = normalize(mat3(model) * normal);
    vec3 t = normalize(mat3(model) * tangent.xyz);
    t = normalize(t - dot(t, n) * n);           // Gram-Schmidt
    vec3 b = cross(n, t);
    TBN = mat3(t, b, n);
    texCoords[0] = texcoord;
    texCoords[1] = texcoord * 3.0;
    vec4 world = model * vec4(position, 1.0);
    worldPos = world.xyz;
    gl_Position = viewProjection * world;
}
