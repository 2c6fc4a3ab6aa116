// exercises: #version 150 compatibility GL_EYE_LINEAR texgen from the fixed-function planes: gl_EyePlaneS[0], gl_EyePlaneT[0] dotted with the eye-space position into gl_TexCoord[0], gl_ModelViewMatrix, ftransform()
// pending: E0300 GLSL error: Unknown variable: gl_EyePlaneS (also gl_EyePlaneT, gl_ObjectPlaneS/T)
#version 150 compatibility

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_TexCoord[0] = vec4(dot(gl_EyePlaneS[0], eye), dot(gl_EyePlaneT[0], eye), 0.0, 1.0);
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
