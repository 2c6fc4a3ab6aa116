// exercises: GLSL 1.50 `invariant gl_Position` redeclaration in a depth-prepass style vertex stage (multi-pass rendering needs bit-identical depth), view-space position passed on
#version 150

invariant gl_Position;
out vec3 viewPos;
out vec2 uv;

uniform mat4 modelView;
uniform mat4 projection;

in vec3 position;
in vec2 texcoord;

void main()
{
    vec4 p = modelView * vec4(position, 1.0);
    viewPos = p.xyz;
    uv = texcoord;
    gl_Position = projection * p;
}
