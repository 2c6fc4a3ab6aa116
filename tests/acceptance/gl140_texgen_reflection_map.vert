// exercises: GLSL 1.40 GL_SPHERE_MAP, GL_REFLECTION_MAP and GL_NORMAL_MAP texgen rewritten for the core profile: view-space reflect(), the sphere-map m = 2 * length(r + (0, 0, 1)) divisor, inverse view rotation via a transposed mat3, selection by a uniform int
#version 140

uniform mat4 modelView;
uniform mat4 projection;
uniform int texgenMode;

in vec4 position;
in vec3 normal;

out vec2 sphereCoord;
out vec3 cubeCoord;

void main()
{
    vec4 eye = modelView * position;
    vec3 u = normalize(eye.xyz + vec3(0.0, 0.0, -0.5));
    vec3 n = normalize(mat3(modelView) * normal);
    vec3 r = reflect(u, n);
    float m = 2.0 * length(r + vec3(0.0, 0.0, 1.0)) + 0.01;
    sphereCoord = r.xy / m + 0.5;
    mat3 eyeToWorld = transpose(mat3(modelView));
    if (texgenMode == 1)
        cubeCoord = eyeToWorld * r;      // GL_REFLECTION_MAP
    else
        cubeCoord = eyeToWorld * n;      // GL_NORMAL_MAP
    gl_Position = projection * eye;
}
