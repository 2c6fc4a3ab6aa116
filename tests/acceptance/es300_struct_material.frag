#version 300 es
// exercises: ES 3.00 samplers inside a uniform struct (struct Material { sampler2D diffuse; sampler2D specular; float shininess; }), sampler passed to a function
precision mediump float;

struct Material {
    sampler2D diffuse;
    sampler2D specular;
    float shininess;
};

uniform Material material;
uniform vec3 lightPos;
uniform vec3 viewPos;

in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;

out vec4 FragColor;

vec3 sampleRGB(sampler2D tex, vec2 uv)
{
    return texture(tex, uv).rgb;
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    vec3 v = normalize(viewPos - FragPos);
    vec3 r = reflect(-l, n);
    vec3 kd = sampleRGB(material.diffuse, TexCoords);
    vec3 ks = sampleRGB(material.specular, TexCoords);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(v, r), 0.0), material.shininess);
    FragColor = vec4(kd * (0.1 + diff) + ks * spec, 1.0);
}
