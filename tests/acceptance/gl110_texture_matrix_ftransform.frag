// exercises: GLSL 1.10 texture2D on gl_TexCoord[0].st and gl_TexCoord[1].xy, modulated by gl_Color (GL_MODULATE as a fragment shader)
#version 110

uniform sampler2D tex0;

void main()
{
    vec4 a = texture2D(tex0, gl_TexCoord[0].st);
    vec4 b = texture2D(tex0, gl_TexCoord[1].xy * 0.5 + 0.25);
    gl_FragColor = mix(a, b, 0.3) * gl_Color;
}
