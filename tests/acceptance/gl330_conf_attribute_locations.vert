// exercises: GLSL 3.30 layout(location = N) on vertex inputs in a non-sequential order (texcoord at 3, position at 0, normal at 5), a vec4 attribute read from a vec3 stream (w defaults to 1), paired with its fragment shader by name-matched outputs
#version 330 core

layout(location = 3) in vec2 texcoord;
layout(location = 0) in vec4 position;
layout(location = 5) in vec3 normal;

uniform mat4 modelViewProjection;

out vec2 uv;
out vec3 n;
out float w;

void main()
{
    uv = texcoord;
    n = normal;
    w = position.w;
    gl_Position = modelViewProjection * vec4(position.xyz, 1.0);
}
