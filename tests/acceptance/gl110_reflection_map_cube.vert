// exercises: GLSL 1.10 GL_REFLECTION_MAP texgen by hand: eye-space reflection of the view vector about the eye normal, written into gl_TexCoord[0].xyz for a cube map, gl_NormalMatrix, gl_ModelViewMatrix, gl_TextureMatrix[0]
#version 110

void main()
{
    vec3 eye = normalize(vec3(gl_ModelViewMatrix * gl_Vertex));
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 r = reflect(eye, n);
    gl_TexCoord[0] = gl_TextureMatrix[0] * vec4(r, 1.0);
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
