// exercises: GLSL 1.10 gl_ClipVertex (the eye-space position that user clip planes are tested against; no plane enabled, so nothing is clipped), ftransform, gl_FrontColor
// pending: E0300 gl_ClipVertex is not lowered: Unknown variable: gl_ClipVertex
#version 110

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_ClipVertex = eye;
    gl_FrontColor = vec4(gl_Normal * 0.5 + 0.5, 1.0) * gl_Color;
    gl_Position = ftransform();
}
