// exercises: #version 150, output interface block `out VS_OUT {...} vs_out;`, transpose(inverse(mat3(model)))
#version 150

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

in vec3 position;
in vec3 normal;
in vec2 texCoord;

out VS_OUT {
    vec3 fragPos;
    vec3 normal;
    vec2 uv;
} vs_out;

void main()
{
    vs_out.fragPos = vec3(model * vec4(position, 1.0));
    vs_out.normal = transpose(inverse(mat3(model))) * normal;
    vs_out.uv = texCoord;
    gl_Position = projection * view * vec4(vs_out.fragPos, 1.0);
}
