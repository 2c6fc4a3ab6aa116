// exercises: input block `in Vertex {...} vertex;`, toon shading with if/else-if bands, rim outline
#version 150

uniform vec3 lightDirection;
uniform vec4 color;

in Vertex {
    vec3 normal;
    vec3 eyeDir;
} vertex;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(vertex.normal);
    float intensity = dot(normalize(lightDirection), n);

    vec4 c;
    if (intensity > 0.95)
        c = color;
    else if (intensity > 0.5)
        c = color * 0.6;
    else if (intensity > 0.25)
        c = color * 0.4;
    else
        c = color * 0.2;

    if (dot(n, normalize(vertex.eyeDir)) < 0.2)
        c = vec4(0.0, 0.0, 0.0, 1.0);

    fragColor = vec4(c.rgb, 1.0);
}
