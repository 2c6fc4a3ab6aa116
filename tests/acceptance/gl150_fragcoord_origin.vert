// exercises: GLSL 1.50 vertex stage paired with a gl_FragCoord-redeclaring fragment stage: model-view-projection transform, texcoord passthrough
#version 150

uniform mat4 modelViewProjection;

in vec3 position;
in vec2 texcoord;

out vec2 uv;

void main()
{
    uv = texcoord;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
