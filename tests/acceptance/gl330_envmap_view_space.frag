// exercises: view-space reflection rotated to world with mat3 viewToWorld = inverse(mat3(view)), samplerCube, uniform bool for refraction
#version 330 core
out vec4 FragColor;

in vec3 viewNormal;
in vec3 viewPosition;

uniform mat4 view;
uniform samplerCube environmentMap;
uniform bool useRefraction;
uniform float refractionRatio = 1.0 / 1.52;

void main()
{
    mat3 viewToWorld = inverse(mat3(view));
    vec3 I = normalize(viewPosition);
    vec3 N = normalize(viewNormal);
    vec3 R;
    if (useRefraction)
        R = refract(I, N, refractionRatio);
    else
        R = reflect(I, N);
    FragColor = vec4(texture(environmentMap, viewToWorld * R).rgb, 1.0);
}
