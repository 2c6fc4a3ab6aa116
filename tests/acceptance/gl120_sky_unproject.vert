// exercises: GLSL 1.20 full-screen sky quad unprojected with gl_ModelViewProjectionMatrixInverse and gl_ProjectionMatrixInverse, gl_Vertex in clip space, gl_ModelViewMatrixInverse for the camera position
#version 120

varying vec3 viewDir;
varying vec3 eyeRay;

void main()
{
    vec4 farPoint = gl_ModelViewProjectionMatrixInverse * vec4(gl_Vertex.xy, 1.0, 1.0);
    vec3 camera = gl_ModelViewMatrixInverse[3].xyz;
    viewDir = farPoint.xyz / farPoint.w - camera;
    vec4 eye = gl_ProjectionMatrixInverse * vec4(gl_Vertex.xy, 1.0, 1.0);
    eyeRay = eye.xyz / eye.w;
    gl_Position = vec4(gl_Vertex.xy, 1.0, 1.0);
}
