// exercises: GLSL 1.20 Cook-Torrance specular: Beckmann distribution with exp of a tan^2 term, geometric attenuation min(1, ...), Schlick Fresnel, energy terms kept away from division by zero
#version 120

uniform float roughness;
uniform float fresnel0;
uniform vec3 baseColor;

varying vec3 normal;
varying vec3 lightVec;
varying vec3 viewVec;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 1.2));
    vec3 l = normalize(lightVec + vec3(0.0, 0.0, 0.5));
    vec3 v = normalize(viewVec + vec3(0.0, 0.0, 0.5));
    vec3 h = normalize(l + v);
    float nl = max(dot(n, l), 0.001);
    float nv = max(dot(n, v), 0.001);
    float nh = max(dot(n, h), 0.001);
    float vh = max(dot(v, h), 0.001);

    float m = 0.2 + 0.5 * roughness;
    float m2 = m * m;
    float nh2 = nh * nh;
    float d = exp((nh2 - 1.0) / (m2 * nh2)) / (3.14159265 * m2 * nh2 * nh2);
    float g = min(1.0, min(2.0 * nh * nv / vh, 2.0 * nh * nl / vh));
    float f = fresnel0 * 0.2 + (1.0 - fresnel0 * 0.2) * pow(1.0 - vh, 5.0);
    float spec = d * g * f / (4.0 * nl * nv);
    vec3 c = baseColor * nl * 0.8 + vec3(min(spec, 2.0)) * nl * 0.3 + 0.05;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
