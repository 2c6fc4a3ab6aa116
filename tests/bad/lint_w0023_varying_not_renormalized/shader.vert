#version 150
in vec3 position;
in vec3 normal;
uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;
out vec3 worldNormal;
void main()
{
    worldNormal = normalize(mat3(modelToWorld) * normal);
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
