// exercises: #version 410 core sphere-map texture-coordinate generation in the vertex stage (the fixed-function GL_SPHERE_MAP formula: r = reflect(u, n), m = 2 * sqrt(rx^2 + ry^2 + (rz + 1)^2)), modelView and projection matrices, normalMatrix
#version 410 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix;

out vec2 vSphereUv;
out float vFacing;

void main()
{
    vec4 eyePos = modelView * vec4(aPos, 1.0);
    vec3 u = normalize(eyePos.xyz);
    vec3 n = normalize(normalMatrix * aNormal);
    vec3 r = reflect(u, n);
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    vSphereUv = r.xy / m + 0.5;
    vFacing = max(dot(n, -u), 0.0);
    gl_Position = projection * eyePos;
}
