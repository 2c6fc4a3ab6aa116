// exercises: GLSL 1.20 invariant qualifier: re-declaring the built-in gl_Position as invariant (user varyings stay non-invariant: in 1.20 their invariance must match the fragment stage's), a position computed through a helper function
#version 120

invariant gl_Position;

uniform mat4 modelViewProjectionMatrix;

attribute vec3 position;
attribute vec2 texcoord;

varying vec2 uv;
varying vec3 shade;

vec4 project(vec3 p)
{
    return modelViewProjectionMatrix * vec4(p, 1.0);
}

void main()
{
    uv = texcoord * 0.8 + 0.1;
    shade = vec3(texcoord, 1.0 - texcoord.x);
    gl_Position = project(position);
}
