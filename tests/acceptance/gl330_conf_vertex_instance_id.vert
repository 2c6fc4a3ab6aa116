// exercises: GLSL 3.30 vertex built-in inputs gl_VertexID and gl_InstanceID used arithmetically (not as an array index): per-vertex colour from the vertex index's bits, the instance index (0 for a single draw) offsetting the position by zero, integer-to-float conversion of built-ins
#version 330 core

layout(location = 0) in vec3 position;
layout(location = 1) in vec2 texcoord;

uniform mat4 mvp;

out vec3 idColour;
out vec2 uv;

void main()
{
    int id = gl_VertexID;
    idColour = vec3(float(id & 1), float((id >> 1) & 1), float((id >> 2) & 1)) * 0.5
             + vec3(texcoord, 0.25) * 0.5;
    uv = texcoord;
    vec3 offset = vec3(float(gl_InstanceID) * 0.5, 0.0, 0.0);
    gl_Position = mvp * vec4(position + offset, 1.0);
}
