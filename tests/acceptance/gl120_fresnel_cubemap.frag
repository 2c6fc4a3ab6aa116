// exercises: GLSL 1.20 environment mapping with a Schlick Fresnel term: reflect and refract into a samplerCube, textureCube, mix by the Fresnel factor, pow
#version 120

uniform samplerCube environment;
uniform float ior;

varying vec3 worldNormal;
varying vec3 worldView;

void main()
{
    vec3 n = normalize(worldNormal * 2.0 - 1.0 + vec3(0.0, 0.0, 1.5));
    vec3 i = normalize(-(worldView + vec3(0.0, 0.0, 0.8)));
    float eta = 1.0 / (1.0 + ior);
    float f0 = pow((1.0 - eta) / (1.0 + eta), 2.0);
    float cosTheta = clamp(dot(-i, n), 0.0, 1.0);
    float fresnel = f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);

    vec3 reflected = textureCube(environment, reflect(i, n)).rgb;
    vec3 refracted = textureCube(environment, refract(i, n, eta)).rgb;
    gl_FragColor = vec4(mix(refracted, reflected, clamp(fresnel * 3.0, 0.0, 1.0)), 1.0);
}
