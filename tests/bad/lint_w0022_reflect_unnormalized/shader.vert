#version 150
in vec3 position;
in vec3 normal;
uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;
out vec3 direction;
void main()
{
    vec4 world = modelToWorld * vec4(position, 1.0);
    vec3 N = mat3(modelToWorld) * normal;
    vec3 I = normalize(world.xyz);
    direction = reflect(I, N);
    gl_Position = viewToClip * worldToView * world;
}
