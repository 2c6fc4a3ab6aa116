#version 300 es
// exercises: ES 3.00 integer vertex input, `flat out int` / `flat out uint` varyings, gl_VertexID

layout(location = 0) in vec3 aPos;
layout(location = 1) in int aObjectId;

uniform mat4 uViewProj;

flat out int vObjectId;
flat out uint vVertex;

void main()
{
    vObjectId = aObjectId;
    vVertex = uint(gl_VertexID);
    gl_Position = uViewProj * vec4(aPos, 1.0);
}
