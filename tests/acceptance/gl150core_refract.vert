// exercises: #version 150 core, refract + reflect + Fresnel term computed per vertex, float out varying
#version 150 core

uniform mat4 model;
uniform mat4 viewProjection;
uniform vec3 cameraPosition;
uniform float eta;
uniform float fresnelPower;

in vec3 position;
in vec3 normal;

out vec3 reflectVec;
out vec3 refractVec;
out float fresnel;

void main()
{
    vec4 worldPos = model * vec4(position, 1.0);
    vec3 n = normalize(mat3(model) * normal);
    vec3 i = normalize(worldPos.xyz - cameraPosition);

    reflectVec = reflect(i, n);
    refractVec = refract(i, n, eta);
    float f = ((1.0 - eta) * (1.0 - eta)) / ((1.0 + eta) * (1.0 + eta));
    fresnel = f + (1.0 - f) * pow(1.0 - dot(-i, n), fresnelPower);

    gl_Position = viewProjection * worldPos;
}
