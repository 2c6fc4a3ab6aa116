// exercises: GLSL 1.30 vertex outputs read back after being written (gl_Position.xy / gl_Position.w for a screen coordinate, a user output modified in place with +=), outputs written from a helper function through a global
#version 130

uniform mat4 modelViewProjection;

in vec3 position;
in vec2 texcoord;

out vec2 screenUV;
out vec3 tint;

void writeTint(float k)
{
    tint = vec3(0.3, 0.5, 0.7) * k;
}

void main()
{
    gl_Position = modelViewProjection * vec4(position, 1.0);
    gl_Position.xy *= 0.9;
    screenUV = gl_Position.xy / gl_Position.w * 0.5 + 0.5;
    writeTint(0.8);
    tint += vec3(texcoord, 0.0) * 0.3;
    tint.b = tint.r * 0.5 + tint.b * 0.5;
}
