// exercises: GLSL 1.20 sky dome drawn on a near quad with compatibility built-ins: a camera-space ray per vertex, rotated to world space by transpose(mat3(gl_ModelViewMatrix)) (the mat3-from-mat4 constructor of 1.20), written to gl_TexCoord[0], gl_ProjectionMatrix, depth set just inside the far plane
#version 120

void main()
{
    vec3 eyeRay = vec3(gl_Vertex.xy, -2.0);
    vec3 worldRay = transpose(mat3(gl_ModelViewMatrix)) * eyeRay;
    gl_TexCoord[0] = vec4(worldRay, 1.0);
    vec4 clip = gl_ProjectionMatrix * vec4(eyeRay, 1.0);
    gl_Position = vec4(clip.xy, clip.w * 0.999, clip.w);
}
