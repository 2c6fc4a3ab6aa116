// exercises: GLSL 1.20 gl_PointSize written by the vertex stage (ignored for triangles, so the picture is the triangles' shading), gl_Position from a uniform matrix, attribute/varying
// pending: E0900 internal error: naga could not write WGSL: Unsupported builtin value: PointSize
#version 120

uniform mat4 modelViewProjection;
attribute vec3 position;
attribute vec2 texcoord;
varying vec2 uv;

void main()
{
    uv = texcoord;
    gl_PointSize = 4.0 + 8.0 * texcoord.x;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
