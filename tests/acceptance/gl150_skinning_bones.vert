// exercises: GLSL 1.50 linear-blend skinning: a uniform mat4 bone palette array indexed by ints computed from an attribute, weights from the colour stream normalised by their sum, mat3 of the blended matrix for normals, invariant gl_Position
#version 150

invariant gl_Position;

uniform mat4 bones[4];
uniform mat4 viewProjection;

in vec3 position;
in vec3 normal;
in vec4 color;
in vec2 texcoord;

out vec3 skinnedNormal;
out vec2 uv;

void main()
{
    vec4 w = color + vec4(0.05);
    w /= dot(w, vec4(1.0));
    ivec4 idx = ivec4(0, 1, 2, 3);
    idx.xy = ivec2(clamp(texcoord * 4.0, 0.0, 3.0));
    mat4 skin = bones[idx.x] * w.x + bones[idx.y] * w.y + bones[idx.z] * w.z + bones[idx.w] * w.w;
    vec4 p = skin * vec4(position, 1.0);
    skinnedNormal = mat3(skin) * normal;
    uv = texcoord;
    gl_Position = viewProjection * p;
}
