#version 300 es
// exercises: ES 3.00 world-space reflection for cube environment map, transpose(inverse(mat3(model))), uniform vec3 eye position

in vec3 position;
in vec3 normal;

uniform mat4 model;
uniform mat4 viewProjection;
uniform vec3 eyePosition;

out vec3 vReflect;

void main()
{
    vec4 wp = model * vec4(position, 1.0);
    vec3 n = normalize(transpose(inverse(mat3(model))) * normal);
    vReflect = reflect(normalize(wp.xyz - eyePosition), n);
    gl_Position = viewProjection * wp;
}
