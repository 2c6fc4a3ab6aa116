// exercises: GLSL 1.30 Gooch technical illustration shading: cool-to-warm blend by N.L, silhouette darkening by N.V with smoothstep, highlight with a smoothstep threshold
#version 130

uniform vec3 surfaceColor;
uniform float alpha;
uniform float beta;

in vec3 normal;
in vec3 lightVec;
in vec3 viewVec;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.9));
    vec3 l = normalize(lightVec - 0.5 + vec3(0.2, 0.2, 0.6));
    vec3 v = normalize(viewVec - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 cool = vec3(0.0, 0.0, 0.55) + alpha * surfaceColor;
    vec3 warm = vec3(0.3, 0.3, 0.0) + beta * surfaceColor;
    float t = (dot(n, l) + 1.0) * 0.5;
    vec3 c = mix(cool, warm, t);
    vec3 r = reflect(-l, n);
    float spec = smoothstep(0.85, 0.95, max(dot(r, v), 0.0));
    float edge = smoothstep(0.1, 0.35, dot(n, v));
    fragColor = vec4(mix(vec3(0.05), c + spec * 0.5, edge), 1.0);
}
