// exercises: GLSL 1.40 classic Blinn-Phong vertex stage with loose uniform mat4/mat3, in/out, eye-space half vector computed per vertex
#version 140

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec3 lightPosition; // eye space

in vec3 vertex;
in vec3 normal;
in vec2 texCoord;

out vec3 N;
out vec3 L;
out vec3 H;
out vec2 uv;

void main()
{
    vec4 p = modelViewMatrix * vec4(vertex, 1.0);
    N = normalMatrix * normal;
    L = normalize(lightPosition - p.xyz);
    H = normalize(L + normalize(-p.xyz));
    uv = texCoord;
    gl_Position = projectionMatrix * p;
}
