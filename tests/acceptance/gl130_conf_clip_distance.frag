// exercises: GLSL 1.30 the fragment stage of a program whose vertex stage writes gl_ClipDistance[2]: the surviving part of the plane shaded by its texture coordinate, gl_FrontFacing
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 col = vec3(uv, 0.4) * (gl_FrontFacing ? 1.0 : 0.5);
    fragColor = vec4(col, 1.0);
}
