// exercises: GLSL 1.20 a uniform struct with sampler members (a LearnOpenGL-style Material { sampler2D diffuse; sampler2D specular; float shininess; }), struct members passed on to texture2D, a loose light direction uniform
#version 120

struct Material {
    sampler2D diffuse;
    sampler2D specular;
    float shininess;
};

uniform Material material;
uniform vec3 lightDir;

varying vec2 uv;
varying vec3 normal;
varying vec3 viewDir;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.9));
    vec3 l = normalize(lightDir + vec3(0.2, 0.4, 1.0));
    vec3 v = normalize(viewDir + vec3(0.0, 0.0, 1.0));
    vec3 h = normalize(l + v);
    vec3 albedo = texture2D(material.diffuse, uv).rgb;
    float specMask = texture2D(material.specular, uv).g;
    float spec = pow(max(dot(n, h), 0.0), material.shininess + 16.0) * specMask;
    gl_FragColor = vec4(albedo * (0.15 + 0.85 * max(dot(n, l), 0.0)) + vec3(spec * 0.5), 1.0);
}
