// exercises: GLSL 1.30 geometric built-ins length, distance, dot, cross, normalize (non-zero vectors), faceforward, reflect, refract (with total internal reflection possible), on vec2/vec3/vec4
#version 130

uniform vec3 lightDir;
uniform float eta;

in vec3 normal;
in vec3 viewVec;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(normal * 2.0 - 1.0 + vec3(0.0, 0.0, 2.5));
    vec3 v = normalize(viewVec - vec3(0.5, 0.5, -1.0));
    vec3 l = normalize(lightDir + vec3(0.1, 0.2, 0.7));
    vec3 nf = faceforward(n, v, n);                 // flips n when it faces along v
    vec3 r = reflect(-l, nf);
    vec3 t = refract(v, nf, 1.0 / (1.0 + eta));
    vec3 tangent = normalize(cross(nf, vec3(0.0, 1.0, 0.0)) + vec3(0.01, 0.0, 0.0));
    float d = distance(uv, vec2(0.5));
    float len4 = length(vec4(uv, 0.5, 0.25));

    float diff = max(dot(nf, l), 0.0);
    float spec = pow(max(dot(r, -v), 0.0), 16.0);
    vec3 col = vec3(0.1) + 0.6 * diff * vec3(0.9, 0.8, 0.7) + 0.3 * spec;
    col += 0.15 * (t * 0.5 + 0.5) + 0.05 * tangent;
    col *= 1.0 - 0.4 * d;
    col *= 0.8 + 0.2 * len4;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
