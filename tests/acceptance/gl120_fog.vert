// exercises: eye-space depth varying for fog, abs, swizzle of mat4 * vec4 result
#version 120

uniform mat4 modelView;
uniform mat4 projection;

attribute vec3 position;
attribute vec2 texcoord;

varying vec2 uv;
varying float eyeDepth;

void main()
{
    vec4 eyePos = modelView * vec4(position, 1.0);
    eyeDepth = abs(eyePos.z);
    uv = texcoord;
    gl_Position = projection * eyePos;
}
