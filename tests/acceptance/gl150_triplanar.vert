// exercises: GLSL 1.50 vertex stage writing an interface block (out VS_OUT { } vs_out), world-space position and normal from a model matrix, mat3(mat4) normal transform
#version 150

uniform mat4 model;
uniform mat4 viewProjection;

in vec3 position;
in vec3 normal;

out VS_OUT {
    vec3 worldPos;
    vec3 worldNormal;
} vs_out;

void main()
{
    vec4 world = model * vec4(position, 1.0);
    vs_out.worldPos = world.xyz;
    vs_out.worldNormal = mat3(model) * normal;
    gl_Position = viewProjection * world;
}
