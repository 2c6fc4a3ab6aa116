// exercises: #version 400 core the outline pass of toon rendering: extrusion of the vertex along its normal by a uniform width, scaled by the clip-space w for a constant screen width, normalMatrix, mvp
#version 400 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

uniform mat4 mvp;
uniform mat3 normalMatrix;
uniform float outlineWidth;

out vec3 vViewNormal;

void main()
{
    vec4 clip = mvp * vec4(aPos, 1.0);
    vec3 n = normalize(normalMatrix * aNormal);
    vec2 extrude = normalize(n.xy + vec2(0.3, 0.2)) * outlineWidth * 0.02 * clip.w;
    vViewNormal = n;
    gl_Position = vec4(clip.xy + extrude, clip.zw);
}
