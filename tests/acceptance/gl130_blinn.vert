// exercises: #version 130, world-space varyings, normal matrix from loose uniform mat3
#version 130

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normalMatrix;

in vec3 vertexPosition;
in vec3 vertexNormal;
in vec2 vertexUV;

out vec3 fragPos;
out vec3 fragNormal;
out vec2 fragUV;

void main()
{
    vec4 world = model * vec4(vertexPosition, 1.0);
    fragPos = world.xyz;
    fragNormal = normalMatrix * vertexNormal;
    fragUV = vertexUV;
    gl_Position = projection * view * world;
}
