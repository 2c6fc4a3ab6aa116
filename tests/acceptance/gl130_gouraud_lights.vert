// exercises: GLSL 1.30 Gouraud shading with a uniform array of three light directions and colours (vec3[3]), a for loop over them, per-vertex ambient + diffuse + Blinn specular, results passed as a smooth vec3
#version 130

uniform mat4 modelViewProjection;
uniform mat3 normalMatrix;
uniform vec3 lightDirs[3];
uniform vec3 lightColors[3];

in vec3 position;
in vec3 normal;

out vec3 litColor;

void main()
{
    vec3 n = normalize(normalMatrix * normal);
    vec3 v = vec3(0.0, 0.0, 1.0);
    vec3 c = vec3(0.08);
    for (int i = 0; i < 3; i++) {
        vec3 l = normalize(lightDirs[i] + vec3(0.0, 0.0, 0.5));
        vec3 h = normalize(l + v);
        c += lightColors[i] * (max(dot(n, l), 0.0) * 0.5 + pow(max(dot(n, h), 0.0), 20.0) * 0.3);
    }
    litColor = c;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
