// exercises: GLSL 1.10 the eye position in object space from gl_ModelViewMatrixInverse, the light in object space, gl_ModelViewMatrixInverseTranspose applied to a normal (equal to gl_NormalMatrix on the upper 3x3), gl_ModelViewProjectionMatrix, user varyings next to gl_TexCoord[0]
#version 110

varying vec3 objNormal;
varying vec3 objView;
varying vec3 objLight;

void main()
{
    vec4 eyeInObject = gl_ModelViewMatrixInverse * vec4(0.0, 0.0, 0.0, 1.0);
    vec4 lightInObject = gl_ModelViewMatrixInverse * gl_LightSource[0].position;
    objView = eyeInObject.xyz / eyeInObject.w - gl_Vertex.xyz;
    objLight = lightInObject.xyz - gl_Vertex.xyz * lightInObject.w;
    objNormal = gl_Normal;
    vec3 eyeNormal = (gl_ModelViewMatrixInverseTranspose * vec4(gl_Normal, 0.0)).xyz;
    gl_TexCoord[0] = vec4(gl_MultiTexCoord0.st, eyeNormal.z, 1.0);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
