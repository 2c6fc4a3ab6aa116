// exercises: #version 150 compatibility gl_FrontColor and gl_BackColor both written in a mirrored draw (every triangle back-facing): without GL_VERTEX_PROGRAM_TWO_SIDE enabled, GL interpolates gl_FrontColor for every face; gl_ModelViewProjectionMatrix, gl_MultiTexCoord0 into gl_TexCoord[0]
#version 150 compatibility

void main()
{
    vec4 p = gl_Vertex;
    p.x = -p.x;                                   // mirrored: the winding flips
    gl_FrontColor = vec4(0.3, 0.9, 0.4, 1.0) * (0.6 + 0.4 * gl_MultiTexCoord0.x);
    gl_BackColor = vec4(0.9, 0.2, 0.5, 1.0);
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = gl_ModelViewProjectionMatrix * p;
}
