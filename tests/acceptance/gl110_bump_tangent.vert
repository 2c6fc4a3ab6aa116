// exercises: GLSL 1.10 normal-mapping setup: tangent passed in gl_MultiTexCoord1, TBN from gl_NormalMatrix, light and eye vectors in tangent space from gl_LightSource[0].position, gl_TexCoord[0] from gl_MultiTexCoord0, ftransform()
#version 110

varying vec3 lightVec;
varying vec3 eyeVec;

void main()
{
    gl_TexCoord[0] = gl_MultiTexCoord0;

    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 t = normalize(gl_NormalMatrix * gl_MultiTexCoord1.xyz);
    vec3 b = cross(n, t) * gl_MultiTexCoord1.w;

    vec3 vVertex = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 tmpVec = gl_LightSource[0].position.xyz - vVertex;
    lightVec = vec3(dot(tmpVec, t), dot(tmpVec, b), dot(tmpVec, n));

    tmpVec = -vVertex;
    eyeVec = vec3(dot(tmpVec, t), dot(tmpVec, b), dot(tmpVec, n));

    gl_Position = ftransform();
}
