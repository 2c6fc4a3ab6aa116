// exercises: #version 110, attribute vec2 texcoord, separate model/view/projection uniform mat4s
#version 110

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

attribute vec3 aPosition;
attribute vec2 aTexCoord;

varying vec2 vTexCoord;

void main()
{
    vTexCoord = aTexCoord;
    gl_Position = projection * view * model * vec4(aPosition, 1.0);
}
