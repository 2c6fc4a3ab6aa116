// exercises: #version 150 compatibility gl_ClipVertex written in eye space for a user clip plane (gl_ClipPlane[0] read), ftransform(), user out varying
// pending: E0300 GLSL error: Unknown variable: gl_ClipVertex
#version 150 compatibility

out vec2 uv;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_ClipVertex = eye;
    uv = gl_MultiTexCoord0.st + 0.0 * gl_ClipPlane[0].xy;
    gl_Position = ftransform();
}
