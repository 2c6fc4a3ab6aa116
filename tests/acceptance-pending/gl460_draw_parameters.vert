// exercises: #version 460 core gl_BaseVertex, gl_BaseInstance, gl_DrawID (GLSL 4.60 shader draw parameters) selecting a per-draw transform and tint, gl_InstanceID, layout(location) in/out
// pending: E0301 gl_DrawID/gl_BaseInstance/gl_BaseVertex: "The type of [20] doesn't match the type stored in [21]" (the draw parameters are not typed int); Mesa here also offers GLSL up to 4.50 only
#version 460 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

uniform mat4 transforms[4];
uniform vec3 tints[4];

layout(location = 0) out vec3 vTint;
layout(location = 1) out vec2 vUv;

void main()
{
    int slot = (gl_DrawID + gl_BaseInstance + gl_InstanceID) % 4;
    vTint = tints[slot] + vec3(float(gl_BaseVertex) * 0.01);
    vUv = aUv;
    gl_Position = transforms[slot] * vec4(aPos, 1.0);
}
