// exercises: GLSL 1.10 geometric built-ins: length, distance, dot, cross, normalize, faceforward, reflect, refract (with and without total internal reflection), on vec2/vec3 and float
#version 110

uniform vec3 lightDir;
uniform float eta;

varying vec3 normal;
varying vec3 viewVec;
varying vec2 uv;

void main()
{
    vec3 n = normalize(normal * 2.0 - 1.0 + vec3(0.0, 0.0, 1.5));
    vec3 v = normalize(viewVec + vec3(0.1, 0.2, 0.6));
    vec3 l = normalize(lightDir + vec3(0.2, 0.3, 1.0));

    // a normal that faces the viewer whichever way the stored one points
    vec3 nf = faceforward(n, -v, n);
    float diffuse = max(dot(nf, l), 0.0);

    vec3 r = reflect(-l, nf);
    float spec = pow(max(dot(r, v), 0.0), 16.0);

    vec3 t = refract(-v, nf, eta);          // eta < 1: always a refracted ray
    vec3 tir = refract(-v, nf, 1.0 / eta);  // may be the zero vector (total internal reflection)

    vec3 tangent = cross(nf, vec3(0.0, 1.0, 0.0));
    float d = distance(uv, vec2(0.5));
    float len = length(tangent) * 0.5 + length(uv - 0.5) * 0.3;

    vec3 color = vec3(0.1) + vec3(0.7, 0.6, 0.5) * diffuse + vec3(spec * 0.5);
    color += 0.15 * abs(t) + 0.1 * abs(tir);
    color *= 1.0 - 0.5 * d;
    gl_FragColor = vec4(clamp(color + 0.1 * len, 0.0, 1.0), 1.0);
}
