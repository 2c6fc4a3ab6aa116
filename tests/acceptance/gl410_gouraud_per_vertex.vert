// exercises: #version 410 core Gouraud shading in the vertex stage: ambient + diffuse + specular (Phong reflect) computed per vertex in view space, modelView/projection/normalMatrix, lightPos uniform, a vec3 colour out
#version 410 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix;
uniform vec3 lightPos;
uniform vec3 objectColor;

layout(location = 0) out vec3 vLitColor;

void main()
{
    vec4 eye = modelView * vec4(aPos, 1.0);
    vec3 n = normalize(normalMatrix * aNormal);
    vec3 l = normalize(lightPos - eye.xyz);
    vec3 v = normalize(-eye.xyz);
    vec3 r = reflect(-l, n);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(v, r), 0.0), 16.0);
    vLitColor = objectColor * (0.15 + 0.7 * diff) + vec3(0.4 * spec);
    gl_Position = projection * eye;
}
