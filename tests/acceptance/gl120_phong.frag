// exercises: per-pixel Phong (ambient/diffuse/specular), reflect, pow, max, loose uniform vec3/float
#version 120

uniform vec3 ambientColor;
uniform vec3 diffuseColor;
uniform vec3 specularColor;
uniform float shininess;

varying vec3 N;
varying vec3 L;
varying vec3 V;

void main()
{
    vec3 n = normalize(N);
    vec3 l = normalize(L);
    vec3 v = normalize(V);
    vec3 r = reflect(-l, n);

    float diff = max(dot(n, l), 0.0);
    float spec = 0.0;
    if (diff > 0.0)
        spec = pow(max(dot(r, v), 0.0), shininess);

    vec3 color = ambientColor + diffuseColor * diff + specularColor * spec;
    gl_FragColor = vec4(color, 1.0);
}
