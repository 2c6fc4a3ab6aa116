// exercises: #version 150 compatibility GL_RESCALE_NORMAL emulation: gl_NormalScale applied to the eye-space normal instead of a normalize, gl_NormalMatrix, gl_Normal, ftransform(), a user `out` varying
// pending: E0300 GLSL error: Unknown variable: gl_NormalScale
#version 150 compatibility

out vec3 eyeNormal;

void main()
{
    eyeNormal = gl_NormalScale * (gl_NormalMatrix * gl_Normal);
    gl_Position = ftransform();
}
