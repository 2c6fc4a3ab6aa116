// exercises: GLSL 1.20 cel shading with soft band edges (smoothstep between quantised levels), a const float array of band levels indexed in a constant loop, rim light, specular blob
#version 120

const float LEVELS[4] = float[4](0.15, 0.4, 0.7, 1.0);

uniform vec3 baseColor;
uniform vec3 lightDir;

varying vec3 normal;
varying vec3 viewDir;

void main()
{
    vec3 n = normalize(normal * 2.0 - 1.0 + vec3(0.0, 0.0, 1.2));
    vec3 l = normalize(lightDir + vec3(0.0, 0.0, 1.0));
    vec3 v = normalize(viewDir + vec3(0.0, 0.0, 1.0));
    float d = max(dot(n, l), 0.0);

    float shade = LEVELS[0];
    for (int i = 1; i < LEVELS.length(); i++)
        shade = mix(shade, LEVELS[i], smoothstep(LEVELS[i - 1] - 0.03, LEVELS[i - 1] + 0.03, d));

    float rim = smoothstep(0.6, 0.9, 1.0 - max(dot(n, v), 0.0));
    float spec = smoothstep(0.93, 0.97, max(dot(reflect(-l, n), v), 0.0));
    gl_FragColor = vec4(baseColor * shade + vec3(0.25) * rim + vec3(0.3) * spec, 1.0);
}
