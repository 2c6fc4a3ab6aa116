#version 300 es
// exercises: ES 3.00, uniform struct Light, Blinn-Phong, texture(), precision highp float
precision highp float;

struct Light {
    vec3 position;
    vec3 color;
    float intensity;
};

uniform Light light;
uniform vec3 cameraPosition;
uniform sampler2D albedo;
uniform float shininess;

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(vNormal);
    vec3 l = normalize(light.position - vWorldPos);
    vec3 v = normalize(cameraPosition - vWorldPos);
    vec3 h = normalize(l + v);
    vec3 base = texture(albedo, vUv).rgb;
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), shininess);
    vec3 c = base * 0.05 + (base * diff + vec3(spec)) * light.color * light.intensity;
    fragColor = vec4(c, 1.0);
}
