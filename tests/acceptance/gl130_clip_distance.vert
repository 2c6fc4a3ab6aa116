// exercises: GLSL 1.30 gl_ClipDistance[] for a user clip plane (water reflection pass): plane from a uniform vec4, out float array redeclared with an explicit size
#version 130

out float gl_ClipDistance[1];

uniform mat4 model;
uniform mat4 viewProjection;
uniform vec4 clipPlane;

in vec3 position;
in vec2 texcoord;

out vec2 uv;

void main()
{
    vec4 world = model * vec4(position, 1.0);
    gl_ClipDistance[0] = dot(world, clipPlane + vec4(0.0, 1.0, 0.0, 0.0));
    uv = texcoord;
    gl_Position = viewProjection * world;
}
