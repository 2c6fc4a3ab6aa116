// exercises: GLSL 3.30 reading gl_Position back after writing it: the clip-space depth z / w read from gl_Position and passed on as a varying, gl_Position.xy scaled after the first write, gl_Position.z adjusted in place (a small depth bias)
#version 330 core

layout(location = 0) in vec3 position;
layout(location = 1) in vec2 texcoord;
uniform mat4 modelViewProjection;

out vec3 shade;

void main()
{
    gl_Position = modelViewProjection * vec4(position, 1.0);
    float ndcDepth = gl_Position.z / gl_Position.w;          // -1..1 in GL's convention
    gl_Position.xy *= 0.9;
    gl_Position.z -= 0.001 * gl_Position.w;
    shade = vec3(texcoord, ndcDepth * 0.5 + 0.5);
}
