// exercises: #version 150 core, output block without instance name, view-space position for fog
#version 150 core

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

in vec3 position;
in vec2 uv;

out VertexData {
    vec3 viewPosition;
    vec2 texCoord;
};

void main()
{
    vec4 vp = view * model * vec4(position, 1.0);
    viewPosition = vp.xyz;
    texCoord = uv;
    gl_Position = projection * vp;
}
