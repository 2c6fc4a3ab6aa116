// exercises: GLSL 1.50 lab-style vertex shader with globals initialised from uniforms (mat3 normalMatrix = mat3(camMatrix * mdlMatrix), mat4 total = projMatrix * camMatrix * mdlMatrix) and from an input (vec3 p = inPosition), Gouraud shade out
#version 150

in vec3 inPosition;
in vec3 inNormal;
in vec2 inTexCoord;

uniform mat4 projMatrix;
uniform mat4 camMatrix;
uniform mat4 mdlMatrix;
uniform vec3 lightSourcesDirPosArr[4];
uniform vec3 lightSourcesColorArr[4];
uniform bool isDirectional[4];

mat3 normalMatrix = mat3(camMatrix * mdlMatrix);
mat4 total = projMatrix * camMatrix * mdlMatrix;
vec3 p = inPosition;

out vec2 texCoord;
out vec3 shade;

void main()
{
    vec3 n = normalize(normalMatrix * inNormal);
    vec3 eyePos = vec3(camMatrix * mdlMatrix * vec4(p, 1.0));
    shade = vec3(0.1);
    for (int i = 0; i < 4; i++) {
        vec3 l;
        if (isDirectional[i])
            l = normalize(mat3(camMatrix) * lightSourcesDirPosArr[i]);
        else
            l = normalize(vec3(camMatrix * vec4(lightSourcesDirPosArr[i], 1.0)) - eyePos);
        shade += lightSourcesColorArr[i] * max(dot(n, l), 0.0);
    }
    texCoord = inTexCoord;
    gl_Position = total * vec4(p, 1.0);
}
