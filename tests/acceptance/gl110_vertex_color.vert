// exercises: #version 110, attribute, varying, loose uniform mat4, gl_Position
#version 110

uniform mat4 modelViewProjection;

attribute vec3 position;
attribute vec3 color;

varying vec3 vColor;

void main()
{
    vColor = color;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
