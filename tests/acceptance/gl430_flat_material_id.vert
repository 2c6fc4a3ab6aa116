// exercises: #version 430 core flat int and flat uint outputs (a material index and a bit mask from gl_VertexID), noperspective and smooth vec outputs, layout(location) on every varying, % and & on ints
#version 430 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

layout(location = 0) flat out int vMaterial;
layout(location = 1) flat out uint vMask;
layout(location = 2) noperspective out vec2 vScreenUv;
layout(location = 3) smooth out vec2 vUv;

uniform mat4 model;

void main()
{
    vMaterial = gl_VertexID % 3;
    vMask = uint(gl_VertexID) & 5u;
    vUv = aUv;
    vec4 p = model * vec4(aPos, 1.0);
    vScreenUv = p.xy * 0.5 + 0.5;
    gl_Position = p;
}
