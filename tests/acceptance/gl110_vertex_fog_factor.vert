// exercises: GLSL 1.10 per-vertex fog factor (exp2) from the eye-space depth, uniform mat4 modelView and projection, a float varying, vertex colour passed through
#version 110

uniform mat4 modelView;
uniform mat4 projection;
uniform float fogDensity;

attribute vec4 vertex;
attribute vec4 color;

varying float fogFactor;
varying vec4 vColor;

void main()
{
    vec4 eye = modelView * vertex;
    float z = length(eye.xyz);
    float fz = fogDensity * 0.4 * z;
    fogFactor = clamp(exp(-fz * fz), 0.0, 1.0);
    vColor = color;
    gl_Position = projection * eye;
}
