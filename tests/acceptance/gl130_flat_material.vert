// exercises: integer vertex input, `flat out int` varying, flat vec3 face colour
#version 130

uniform mat4 modelViewProjection;

in vec3 position;
in vec3 normal;
in int materialIndex;

flat out int matId;
flat out vec3 faceNormal;

void main()
{
    matId = materialIndex;
    faceNormal = normal;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
