// exercises: GLSL 1.10 hemisphere lighting (Orange Book): sky and ground colours mixed by the eye-space normal's angle to a light direction, gl_NormalMatrix, gl_ModelViewMatrix, gl_LightSource[0].position as the sky direction, gl_FrontColor, ftransform
#version 110

uniform vec3 skyColor;
uniform vec3 groundColor;

void main()
{
    vec3 eye = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - eye);
    float a = 0.5 + 0.5 * dot(n, l);
    gl_FrontColor = vec4(mix(groundColor, skyColor, a), 1.0);
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
