// exercises: #version 450 core user clip planes: gl_ClipDistance[1] from a uniform plane and gl_CullDistance[1] (GLSL 4.50), written alongside gl_Position
#version 450 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

uniform mat4 mvp;
uniform vec4 clipPlane;

out float gl_ClipDistance[1];
out float gl_CullDistance[1];
out vec2 vUv;

void main()
{
    vec4 world = vec4(aPos, 1.0);
    gl_ClipDistance[0] = dot(world.xy, normalize(clipPlane.xy + 0.1)) + (clipPlane.w - 0.5) * 0.5;
    gl_CullDistance[0] = 1.0;
    vUv = aUv;
    gl_Position = mvp * world;
}
