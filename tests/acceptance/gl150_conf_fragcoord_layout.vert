// exercises: GLSL 1.50 the vertex stage of a program whose fragment stage redeclares gl_FragCoord with layout(origin_upper_left, pixel_center_integer): the plane through a uniform matrix, its texture coordinate passed on
#version 150

uniform mat4 modelViewProjection;
in vec3 position;
in vec2 texcoord;
out vec2 uv;

void main()
{
    uv = texcoord;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
