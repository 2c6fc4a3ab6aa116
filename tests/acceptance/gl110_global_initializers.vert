// exercises: GLSL 1.10 globals initialised from uniforms and attributes (non-constant initializers: mat4 modelView = viewMatrix * modelMatrix, a mat3 normalMatrix built from its columns since 1.10 has no mat3(mat4), vec2 uv = texCoord), a global used by a helper function
#version 110

uniform mat4 projMatrix;
uniform mat4 viewMatrix;
uniform mat4 modelMatrix;
uniform vec3 lightPos; // world space

attribute vec3 position;
attribute vec3 normal;
attribute vec2 texCoord;

mat4 modelView = viewMatrix * modelMatrix;
mat3 normalMatrix = mat3(modelView[0].xyz, modelView[1].xyz, modelView[2].xyz);
vec2 uv = texCoord;
vec3 eyeLight = vec3(viewMatrix * vec4(lightPos, 1.0));

varying vec2 vUv;
varying vec3 vNormal;
varying vec3 vToLight;

vec3 toEye(vec3 p)
{
    return vec3(modelView * vec4(p, 1.0));
}

void main()
{
    vec3 eyePos = toEye(position);
    vUv = uv;
    vNormal = normalMatrix * normal;
    vToLight = eyeLight - eyePos;
    gl_Position = projMatrix * vec4(eyePos, 1.0);
}
