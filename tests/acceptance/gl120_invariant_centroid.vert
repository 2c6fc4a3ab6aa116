// exercises: GLSL 1.20 invariant gl_Position (the built-in redeclared invariant, as multipass renderers do for depth-equal passes), centroid varying outputs next to plain varyings
#version 120

invariant gl_Position;

uniform mat4 modelViewProjection;

attribute vec4 position;
attribute vec2 texcoord;
attribute vec3 normal;

centroid varying vec2 vUv;
varying vec3 vNormal;
varying float vDepth;

void main()
{
    vUv = texcoord;
    vNormal = normal * 0.5 + 0.5;
    gl_Position = modelViewProjection * position;
    vDepth = gl_Position.z / gl_Position.w * 0.5 + 0.5;
}
