// exercises: GLSL 1.30 winding and gl_FrontFacing: the vertex stage negates x after the projection, which makes every triangle wind the other way on screen, so the fragment stage sees back faces; paired with its fragment shader
#version 130

uniform mat4 modelViewProjection;
in vec3 position;
in vec2 texcoord;
out vec2 uv;

void main()
{
    uv = texcoord;
    vec4 p = modelViewProjection * vec4(position, 1.0);
    gl_Position = vec4(-p.x, p.y, p.z, p.w);    // mirrored: clockwise on screen
}
