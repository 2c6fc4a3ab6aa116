// exercises: world-space reflection vector for cube mapping, mat3(mat4) constructor, uniform vec3 cameraPos
#version 120

uniform mat4 model;
uniform mat4 viewProjection;
uniform vec3 cameraPos;

attribute vec3 position;
attribute vec3 normal;

varying vec3 reflectDir;

void main()
{
    vec4 worldPos = model * vec4(position, 1.0);
    vec3 worldNormal = normalize(mat3(model) * normal);
    vec3 incident = normalize(worldPos.xyz - cameraPos);
    reflectDir = reflect(incident, worldNormal);
    gl_Position = viewProjection * worldPos;
}
