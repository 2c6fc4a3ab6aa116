// exercises: GLSL 1.30 environment mapping on a samplerCube: reflection with reflect(), per-channel refraction with refract() (chromatic dispersion), Schlick Fresnel with pow on a clamped positive base, texture() on a cube map
#version 130

uniform samplerCube environment;
uniform float ior;

in vec3 worldNormal;
in vec3 viewDir;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(worldNormal - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 i = normalize(viewDir - 0.5 + vec3(0.0, 0.0, -1.2));
    vec3 r = reflect(i, n);
    float eta = 1.0 / (1.2 + ior * 0.4);
    vec3 tr = refract(i, n, eta * 0.98);
    vec3 tg = refract(i, n, eta);
    vec3 tb = refract(i, n, eta * 1.02);
    vec3 refracted = vec3(texture(environment, tr).r, texture(environment, tg).g, texture(environment, tb).b);
    vec3 reflected = texture(environment, r).rgb;
    float f0 = 0.04;
    float fres = f0 + (1.0 - f0) * pow(clamp(1.0 - dot(-i, n), 0.0, 1.0), 5.0);
    fragColor = vec4(mix(refracted, reflected, fres), 1.0);
}
