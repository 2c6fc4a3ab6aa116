// exercises: #version 330 core an out interface block with an instance name (out VS_OUT { ... } vs_out) carrying position, normal, uv and a colour, a uniform block without an instance name (layout(std140) uniform Matrices), layout(location) attributes
#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoords;
layout(location = 3) in vec4 aColor;

layout(std140) uniform Matrices {
    mat4 projection;
    mat4 view;
};
uniform mat4 model;

out VS_OUT {
    vec3 FragPos;
    vec3 Normal;
    vec2 TexCoords;
    vec4 Color;
} vs_out;

void main()
{
    vs_out.FragPos = vec3(model * vec4(aPos, 1.0));
    vs_out.Normal = mat3(model) * aNormal;
    vs_out.TexCoords = aTexCoords;
    vs_out.Color = aColor;
    gl_Position = vec4(vs_out.FragPos, 1.0) + projection * view * vec4(aPos, 0.0) * 0.1;
}
