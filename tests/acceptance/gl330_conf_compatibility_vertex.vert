// exercises: GLSL 3.30 compatibility profile vertex stage (#version 330 compatibility): ftransform(), gl_Vertex, gl_MultiTexCoord0, gl_ModelViewProjectionMatrix next to a user out varying and layout-free user attributes
#version 330 compatibility

out vec2 uv;
out vec3 shade;

void main()
{
    uv = gl_MultiTexCoord0.st;
    shade = vec3(gl_Vertex.xy * 0.5 + 0.5, 0.5);
    gl_Position = ftransform();
}
