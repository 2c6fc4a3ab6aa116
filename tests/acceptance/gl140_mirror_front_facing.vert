// exercises: GLSL 1.40 planar-mirror pass: the geometry reflected through the x = 0 plane with a mirror matrix (determinant -1, so the winding flips and every triangle becomes back-facing), texcoord and normal passthrough
#version 140

uniform mat4 modelViewProjection;

in vec3 position;
in vec3 normal;
in vec2 texcoord;

out vec2 uv;
out vec3 n;

void main()
{
    const mat4 mirror = mat4(-1.0, 0.0, 0.0, 0.0,
                              0.0, 1.0, 0.0, 0.0,
                              0.0, 0.0, 1.0, 0.0,
                              0.0, 0.0, 0.0, 1.0);
    uv = texcoord;
    n = normal;
    gl_Position = modelViewProjection * mirror * vec4(position * 0.9, 1.0);
}
