// exercises: GLSL 1.10 compatibility attributes and matrices with user varyings only (so a generated fragment stage can read them): gl_Vertex, gl_Normal, gl_Color, gl_MultiTexCoord0, gl_ModelViewMatrix, gl_NormalMatrix, gl_ProjectionMatrix, gl_LightSource[0].position
#version 110

varying vec3 eyeNormal;
varying vec3 toLight;
varying vec2 texCoord;
varying vec4 vertexColor;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    eyeNormal = normalize(gl_NormalMatrix * gl_Normal) * 0.5 + 0.5;
    toLight = normalize(gl_LightSource[0].position.xyz - eye.xyz) * 0.5 + 0.5;
    texCoord = gl_MultiTexCoord0.st;
    vertexColor = gl_Color;
    gl_Position = gl_ProjectionMatrix * eye;
}
