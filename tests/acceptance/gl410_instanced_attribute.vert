// exercises: #version 410 core LearnOpenGL instancing with an instanced-array style attribute (layout(location = 2) in vec2 aOffset, one value per instance under glVertexAttribDivisor), a per-instance scale from gl_InstanceID, a colour attribute passed on
#version 410 core
layout(location = 0) in vec2 aPos;
layout(location = 1) in vec3 aColor;
layout(location = 2) in vec2 aOffset;

layout(location = 0) out vec3 fColor;

void main()
{
    vec2 pos = aPos * (1.0 - float(gl_InstanceID) / 100.0);
    fColor = aColor;
    gl_Position = vec4(pos + aOffset * 0.1, 0.0, 1.0);
}
