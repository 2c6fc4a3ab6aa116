// exercises: projective texturing (slide projector), texture matrix uniform, vec4 varying for texture2DProj
#version 120

uniform mat4 model;
uniform mat4 viewProjection;
uniform mat4 projectorMatrix; // bias * projectorProj * projectorView

attribute vec3 position;
attribute vec3 normal;

varying vec4 projCoord;
varying vec3 worldNormal;
varying vec3 worldPos;

void main()
{
    vec4 wp = model * vec4(position, 1.0);
    worldPos = wp.xyz;
    worldNormal = mat3(model) * normal;
    projCoord = projectorMatrix * wp;
    gl_Position = viewProjection * wp;
}
