// exercises: #version 410 core geometric built-ins: length, distance, dot, cross, normalize on vec2/vec3/vec4, faceforward, reflect, refract with an eta below one (total internal reflection handled), environment lookups with a samplerCube
#version 410 core
uniform samplerCube envMap;
uniform vec3 cameraPos;
uniform float ior;

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 i = normalize(vWorldPos - cameraPos - vec3(0.0, 0.0, 1.0));
    vec3 nf = faceforward(n, i, n);
    vec3 r = reflect(i, nf);
    vec3 t = refract(i, nf, 1.0 / (1.0 + ior));
    vec3 tir = refract(i, nf, 1.5);                        // may be vec3(0) at grazing angles
    vec3 reflected = texture(envMap, r).rgb;
    vec3 refracted = texture(envMap, t).rgb;
    float fresnel = 0.1 + 0.9 * pow(1.0 - max(dot(-i, nf), 0.0), 3.0);

    vec2 p = vUv - 0.5;
    float rings = length(p) + distance(vUv, vec2(0.2, 0.8)) * 0.5;
    vec3 side = cross(n, vec3(0.0, 1.0, 0.0));
    vec4 q = normalize(vec4(vWorldPos, 1.0));
    float extra = length(side) * 0.2 + dot(q, vec4(0.25)) * 0.2 + length(tir) * 0.1;
    vec3 c = mix(refracted, reflected, fresnel) * 0.8 + vec3(rings * 0.15, extra, normalize(p + 0.01).x * 0.1 + 0.1);
    FragColor = vec4(c, 1.0);
}
