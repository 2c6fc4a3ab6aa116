// exercises: GLSL 1.30 flat-shaded faces: a `flat out vec3` colour and a `flat out int` computed per vertex from the position (each triangle takes its provoking vertex's value), gl_VertexID parity
#version 130

uniform mat4 modelViewProjection;

in vec3 position;
in vec3 normal;

flat out vec3 faceColor;
flat out int vertexParity;

void main()
{
    faceColor = vec3(0.5) + 0.3 * vec3(position.x, position.y, -position.x);
    vertexParity = gl_VertexID % 2;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
