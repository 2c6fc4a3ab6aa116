// exercises: #version 430 core flat int and flat uint outputs constant over each draw (a material index and a flag mask from gl_InstanceID and a uniform int), noperspective and smooth vec2 outputs, layout(location) on every varying
#version 430 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

layout(location = 0) flat out int vMaterial;
layout(location = 1) flat out uint vMask;
layout(location = 2) noperspective out vec2 vScreenUv;
layout(location = 3) smooth out vec2 vUv;

uniform mat4 mvp;
uniform int materialBase;

void main()
{
    vMaterial = (materialBase + gl_InstanceID) % 3;
    vMask = uint(materialBase + gl_InstanceID) | 4u;
    vUv = aUv;
    vec4 p = mvp * vec4(aPos, 1.0);
    vScreenUv = p.xy / p.w * 0.5 + 0.5;
    gl_Position = p;
}
