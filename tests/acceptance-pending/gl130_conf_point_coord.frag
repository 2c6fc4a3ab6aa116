// exercises: GLSL 1.30 gl_PointCoord in a fragment shader drawn for triangles (undefined for triangles, so it is read only when a uniform says points are drawn, which it does not here), gl_FrontFacing
// pending: E0900 internal error: naga could not write WGSL: Unsupported builtin value: PointCoord
#version 130

uniform int primitiveKind;     // 0: points
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = uv;
    if (primitiveKind == 0)
        p = gl_PointCoord;
    fragColor = vec4(p, gl_FrontFacing ? 0.4 : 0.8, 1.0);
}
