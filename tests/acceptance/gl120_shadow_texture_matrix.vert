// exercises: GLSL 1.20 classic shadow-map setup: gl_TextureMatrix[7] holding bias * lightProjection * lightView * inverse(camera view), gl_ModelViewMatrix * gl_Vertex into gl_TexCoord[1], gl_MultiTexCoord0, gl_NormalMatrix, gl_LightSource[0]
#version 120

varying vec3 normal;
varying vec3 lightVec;

void main()
{
    vec4 eyePos = gl_ModelViewMatrix * gl_Vertex;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_TextureMatrix[7] * eyePos;
    normal = gl_NormalMatrix * gl_Normal;
    lightVec = gl_LightSource[0].position.xyz - eyePos.xyz;
    gl_Position = gl_ProjectionMatrix * eyePos;
}
