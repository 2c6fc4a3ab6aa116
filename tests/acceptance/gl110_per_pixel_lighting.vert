// exercises: GLSL 1.10 per-pixel lighting setup with compatibility built-ins: gl_ModelViewMatrix, gl_ProjectionMatrix, gl_NormalMatrix, gl_MultiTexCoord0, gl_TextureMatrix[0], gl_TexCoord[0], gl_LightSource[0].position
#version 110

varying vec3 normal;
varying vec3 lightDir;
varying vec3 eyeVec;

void main()
{
    normal = gl_NormalMatrix * gl_Normal;
    vec4 vVertex = gl_ModelViewMatrix * gl_Vertex;
    lightDir = vec3(gl_LightSource[0].position.xyz - vVertex.xyz);
    eyeVec = -vVertex.xyz;
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_Position = gl_ProjectionMatrix * vVertex;
}
