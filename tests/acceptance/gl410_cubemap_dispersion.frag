// exercises: #version 410 core chromatic dispersion: three refract() calls with per-channel indices of refraction, a Fresnel-weighted reflect(), samplerCube lookups, mix by a Schlick term
#version 410 core
uniform samplerCube environment;
uniform vec3 cameraPos;
uniform vec3 etaRatio;   // per channel

in vec3 vWorldPos;
in vec3 vNormal;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.8));
    vec3 i = normalize(vWorldPos - cameraPos - vec3(0.0, 0.0, 1.0));
    vec3 eta = 0.6 + etaRatio * 0.3;
    vec3 tr = refract(i, n, eta.r);
    vec3 tg = refract(i, n, eta.g);
    vec3 tb = refract(i, n, eta.b);
    vec3 refracted = vec3(texture(environment, tr).r, texture(environment, tg).g, texture(environment, tb).b);
    vec3 reflected = texture(environment, reflect(i, n)).rgb;
    float f0 = 0.04;
    float fresnel = f0 + (1.0 - f0) * pow(1.0 - max(dot(-i, n), 0.0), 5.0);
    FragColor = vec4(mix(refracted, reflected, fresnel), 1.0);
}
