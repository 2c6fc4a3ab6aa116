// exercises: #version 150 compatibility colour sum as GL_SEPARATE_SPECULAR_COLOR does it: texture modulated by gl_Color, then gl_SecondaryColor added after texturing, gl_TexCoord[0], gl_FragColor
#version 150 compatibility

uniform sampler2D tex;

void main()
{
    vec4 t = texture(tex, gl_TexCoord[0].st * 0.5 + 0.5);
    gl_FragColor = vec4(t.rgb * gl_Color.rgb + gl_SecondaryColor.rgb, 1.0);
}
