// exercises: samplerCube sampled twice with texture(), mix by Fresnel varying
#version 150 core

uniform samplerCube environment;

in vec3 reflectVec;
in vec3 refractVec;
in float fresnel;

out vec4 fragColor;

void main()
{
    vec3 reflected = texture(environment, reflectVec).rgb;
    vec3 refracted = texture(environment, refractVec).rgb;
    fragColor = vec4(mix(refracted, reflected, clamp(fresnel, 0.0, 1.0)), 1.0);
}
