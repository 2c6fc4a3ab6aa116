// exercises: GLSL 1.10 gl_FrontFacing after a winding-reversing (mirrored) vertex transform: front and back faces get different textures; gl_Color (the front colour: two-sided vertex colours need GL_VERTEX_PROGRAM_TWO_SIDE)
#version 110

uniform sampler2D frontTex;

void main()
{
    vec3 t = texture2D(frontTex, gl_TexCoord[0].st).rgb;
    vec3 c = gl_FrontFacing ? t * gl_Color.rgb : vec3(1.0) - t * 0.5;
    gl_FragColor = vec4(c, 1.0);
}
