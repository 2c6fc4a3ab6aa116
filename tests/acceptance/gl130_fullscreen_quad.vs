// exercises: .vs extension, #version 130, full-screen quad pass-through (NDC positions + uv)
#version 130

in vec2 position;
in vec2 texCoord;

out vec2 texCoords;

void main()
{
    texCoords = texCoord;
    gl_Position = vec4(position, 0.0, 1.0);
}
