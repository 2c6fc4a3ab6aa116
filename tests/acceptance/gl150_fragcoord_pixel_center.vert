// exercises: GLSL 1.50 vertex stage for a screen-space pass: positions scaled straight to clip space (no matrices), uv from the texcoord stream
#version 150

in vec3 position;
in vec2 texcoord;

out vec2 uv;

void main()
{
    uv = texcoord;
    gl_Position = vec4(position.xy * 1.2, 0.0, 1.0);
}
