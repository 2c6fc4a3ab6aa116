#version 300 es
// exercises: ES 3.00 vertex, fog distance out varying, model-view split, no layout qualifiers

in vec4 position;
in vec3 normal;
in vec2 texcoord;

uniform mat4 modelView;
uniform mat4 projection;

out vec2 vTexcoord;
out vec3 vNormal;
out float vFogDistance;

void main()
{
    vec4 eye = modelView * position;
    vFogDistance = length(eye.xyz);
    vNormal = mat3(modelView) * normal;
    vTexcoord = texcoord;
    gl_Position = projection * eye;
}
