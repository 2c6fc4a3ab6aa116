// exercises: texture coordinate generation (GL_SPHERE_MAP emulation), reflect, normal matrix as uniform mat3
#version 110

uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix;

attribute vec4 vertex;
attribute vec3 normal;

varying vec2 sphereCoord;

void main()
{
    vec4 eyePos = modelView * vertex;
    vec3 u = normalize(eyePos.xyz);
    vec3 n = normalize(normalMatrix * normal);
    vec3 r = reflect(u, n);
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    sphereCoord = vec2(r.x / m + 0.5, r.y / m + 0.5);
    gl_Position = projection * eyePos;
}
