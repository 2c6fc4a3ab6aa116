// exercises: #version 150, unnamed-struct-like output block with instance name `Vertex`, normal via mat3(modelView)
#version 150

uniform mat4 modelView;
uniform mat4 projection;

in vec3 position;
in vec3 normal;

out Vertex {
    vec3 normal;
    vec3 eyeDir;
} vertex;

void main()
{
    vec4 eyePos = modelView * vec4(position, 1.0);
    vertex.normal = mat3(modelView) * normal;
    vertex.eyeDir = -eyePos.xyz;
    gl_Position = projection * eyePos;
}
