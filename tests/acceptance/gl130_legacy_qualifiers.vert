// exercises: GLSL 1.30 deprecated-but-legal storage qualifiers in a ported 1.20 shader: `attribute` inputs and `varying` outputs under #version 130, mixed with a 1.30 `out`, gl_Position from uniforms
#version 130

uniform mat4 modelViewProjection;
uniform mat3 normalMatrix;

attribute vec3 position;
attribute vec3 normal;
attribute vec2 texcoord;

varying vec3 vNormal;
varying vec2 vUV;
out float vHeight;

void main()
{
    vNormal = normalMatrix * normal;
    vUV = texcoord;
    vHeight = position.y * 0.5 + 0.5;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
