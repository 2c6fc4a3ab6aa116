// exercises: GLSL 1.20 loose non-square matrix uniforms: a mat4x3 affine model transform (4 columns of 3, the compact form of a skinning or instance matrix), a mat2x3 mapping texture coordinates to a colour, beside a mat4 projection
#version 120

uniform mat4 projection;
uniform mat4x3 modelAffine;
uniform mat2x3 colorFromUv;

attribute vec3 position;
attribute vec2 texcoord;

varying vec2 vUv;
varying vec3 vColor;

void main()
{
    mat4x3 model = modelAffine + mat4x3(1.0);          // zero from the oracle: the identity then
    vec3 world = model * vec4(position, 1.0);
    vUv = texcoord;
    vColor = vec3(0.3) + colorFromUv * texcoord + vec3(texcoord, 0.5) * 0.4;
    gl_Position = projection * vec4(world * 0.5, 1.0);
}
