// exercises: GLSL 1.30 gl_ClipDistance[] written for two user clip planes (a diagonal cut and a horizontal cut), redeclared with an explicit size, the clip values computed from the object-space position
#version 130

out float gl_ClipDistance[2];

uniform mat4 modelViewProjection;
in vec3 position;
in vec2 texcoord;
out vec2 uv;

void main()
{
    uv = texcoord;
    gl_ClipDistance[0] = position.x + position.y + 0.6;
    gl_ClipDistance[1] = 0.5 - position.y;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
