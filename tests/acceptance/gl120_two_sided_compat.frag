// exercises: GLSL 1.20 fragment with gl_Color and gl_SecondaryColor (the front colours; the back ones only with GL_VERTEX_PROGRAM_TWO_SIDE), gl_FrontFacing, texture2D on gl_TexCoord[0]
#version 120

uniform sampler2D decal;

void main()
{
    vec4 base = texture2D(decal, gl_TexCoord[0].st);
    vec3 color = base.rgb * gl_Color.rgb + gl_SecondaryColor.rgb;
    if (!gl_FrontFacing)
        color *= 0.8;
    gl_FragColor = vec4(color, base.a * gl_Color.a);
}
