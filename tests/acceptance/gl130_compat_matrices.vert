// exercises: GLSL 1.30 (compatibility built-ins still present before 1.40) with in/out user varyings but gl_Vertex, gl_Normal, gl_MultiTexCoord0, gl_ModelViewMatrix, gl_NormalMatrix and gl_ModelViewProjectionMatrix from the fixed-function state
#version 130

out vec3 eyeNormal;
out vec3 eyePos;
out vec2 texCoord;

void main()
{
    eyeNormal = gl_NormalMatrix * gl_Normal;
    eyePos = vec3(gl_ModelViewMatrix * gl_Vertex);
    texCoord = gl_MultiTexCoord0.st;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
