// exercises: GLSL 1.10 Gouraud colour gl_Color times a texture on gl_TexCoord[0]
#version 110

uniform sampler2D decal;

void main()
{
    gl_FragColor = gl_Color * (0.5 + 0.5 * texture2D(decal, gl_TexCoord[0].st));
}
