// exercises: GLSL 1.10 compatibility fragment inputs gl_Color, gl_SecondaryColor and gl_TexCoord[0]/gl_TexCoord[1] (fed by the vertex stage's gl_FrontColor, gl_FrontSecondaryColor and gl_TexCoord writes), gl_FragColor
#version 110

uniform sampler2D tex;

void main()
{
    vec4 t = texture2D(tex, gl_TexCoord[0].st);
    vec3 col = t.rgb * gl_Color.rgb * 0.6 + gl_SecondaryColor.rgb * 0.2 + vec3(gl_TexCoord[1].st, 0.0) * 0.2;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
