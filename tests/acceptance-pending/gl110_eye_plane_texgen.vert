// exercises: GLSL 1.10 fixed-function texgen state in a shader: gl_EyePlaneS/T (GL_EYE_LINEAR) and gl_ObjectPlaneS/T (GL_OBJECT_LINEAR), gl_TexCoord[0] and [1]
// pending: E0300 the texgen plane state (gl_EyePlaneS/T, gl_ObjectPlaneS/T) is not lowered: Unknown variable: gl_EyePlaneS
#version 110

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_TexCoord[0] = vec4(dot(eye, gl_EyePlaneS[0]), dot(eye, gl_EyePlaneT[0]), 0.0, 1.0);
    gl_TexCoord[1] = vec4(dot(gl_Vertex, gl_ObjectPlaneS[0]), dot(gl_Vertex, gl_ObjectPlaneT[0]), 0.0, 1.0);
    gl_Position = ftransform();
}
