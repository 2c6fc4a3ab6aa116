// exercises: GLSL 1.30 gl_FrontFacing on triangles whose winding the vertex stage reversed (false everywhere with the default counter-clockwise front face), gl_FragCoord.x against the mirrored texture coordinate
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 front = vec3(0.9, 0.5, 0.2);
    vec3 back = vec3(0.2, 0.5, 0.9);
    vec3 col = (gl_FrontFacing ? front : back) * (0.5 + 0.5 * uv.x);
    fragColor = vec4(col, 1.0);
}
