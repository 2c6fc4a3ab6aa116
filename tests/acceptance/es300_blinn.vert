#version 300 es
// exercises: ES 3.00 vertex without layout qualifiers, world-space normal with uniform mat3, several outs

in vec3 position;
in vec3 normal;
in vec2 uv;

uniform mat4 modelMatrix;
uniform mat4 viewProjectionMatrix;
uniform mat3 normalMatrix;

out vec3 vWorldPos;
out vec3 vNormal;
out vec2 vUv;

void main()
{
    vec4 wp = modelMatrix * vec4(position, 1.0);
    vWorldPos = wp.xyz;
    vNormal = normalMatrix * normal;
    vUv = uv;
    gl_Position = viewProjectionMatrix * wp;
}
