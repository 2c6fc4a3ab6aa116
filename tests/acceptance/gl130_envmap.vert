// exercises: #version 130, eye-space reflection rotated back to world with uniform mat3 inverse view rotation
#version 130

uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix;
uniform mat3 inverseViewRotation;

in vec3 position;
in vec3 normal;

out vec3 reflectDir;

void main()
{
    vec4 eye = modelView * vec4(position, 1.0);
    vec3 n = normalize(normalMatrix * normal);
    reflectDir = inverseViewRotation * reflect(normalize(eye.xyz), n);
    gl_Position = projection * eye;
}
