// exercises: GLSL 1.10 chromatic dispersion through glass: three refract() calls with per-channel ratios of indices, three textureCube lookups, one channel from each, faceforward for a normal facing the eye
#version 110

uniform samplerCube cubeMap;
uniform vec3 etaRatio;

varying vec3 normal;
varying vec3 incident;

void main()
{
    vec3 i = normalize(incident - vec3(0.5, 0.5, 1.5));
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 1.0));
    n = faceforward(n, i, n);
    vec3 eta = 0.6 + 0.3 * etaRatio;                      // all below 1: no total internal reflection
    vec3 tr = refract(i, n, eta.r);
    vec3 tg = refract(i, n, eta.g);
    vec3 tb = refract(i, n, eta.b);
    vec3 color;
    color.r = textureCube(cubeMap, tr).r;
    color.g = textureCube(cubeMap, tg).g;
    color.b = textureCube(cubeMap, tb).b;
    vec3 reflected = textureCube(cubeMap, reflect(i, n)).rgb;
    gl_FragColor = vec4(mix(color, reflected, 0.25), 1.0);
}
