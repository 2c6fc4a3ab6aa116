// exercises: #version 330 core invariant gl_Position redeclaration, precision qualifiers on desktop GLSL (precision highp float; highp/mediump/lowp on declarations, no effect), a depth-prepass-safe transform
#version 330 core
precision highp float;
invariant gl_Position;

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

uniform highp mat4 mvp;
uniform mediump float wobble;

out vec2 vUv;
out lowp vec3 vShade;

void main()
{
    highp vec4 p = mvp * vec4(aPos, 1.0);
    mediump float s = 0.5 + 0.5 * aUv.x * wobble;
    vUv = aUv;
    vShade = vec3(s, aUv.y, 1.0 - s);
    gl_Position = p;
}
