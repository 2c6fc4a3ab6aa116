// exercises: two attribute texcoord sets passed through, uniform vec2 texture offset/scale (scrolling)
#version 120

uniform mat4 mvp;
uniform vec2 uvScale;
uniform vec2 uvOffset;

attribute vec3 position;
attribute vec2 texCoordA;
attribute vec2 texCoordB;

varying vec2 texCoord0;
varying vec2 texCoord1;

void main()
{
    texCoord0 = texCoordA * uvScale + uvOffset;
    texCoord1 = texCoordB;
    gl_Position = mvp * vec4(position, 1.0);
}
