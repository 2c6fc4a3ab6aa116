// exercises: toon/cel shading with step thresholds, silhouette darkening, uniform float initialiser (1.20)
#version 120

uniform vec3 lightDir;
uniform vec3 baseColor;
uniform float outlineWidth = 0.3;
uniform float levels = 4.0;

varying vec3 normal;
varying vec3 viewDir;

void main()
{
    vec3 n = normalize(normal);
    vec3 l = normalize(lightDir);
    float intensity = max(dot(n, l), 0.0);
    intensity = floor(intensity * levels) / levels;

    vec3 color = baseColor * (0.3 + 0.7 * intensity);

    float rim = dot(n, normalize(viewDir));
    if (rim < outlineWidth)
        color = vec3(0.0);

    gl_FragColor = vec4(color, 1.0);
}
