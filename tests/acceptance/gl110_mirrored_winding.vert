// exercises: GLSL 1.10 a mirrored draw: the vertex shader negates x in clip space, which reverses the triangles' winding, so the plane is seen from its back as OpenGL counts faces (counter-clockwise front), gl_FrontColor and gl_BackColor both written, ftransform
#version 110

void main()
{
    vec4 p = ftransform();
    gl_Position = vec4(-p.x, p.yzw);
    gl_FrontColor = vec4(0.9, 0.6, 0.2, 1.0);
    gl_BackColor = vec4(0.2, 0.5, 0.9, 1.0);
    gl_TexCoord[0] = gl_MultiTexCoord0;
}
