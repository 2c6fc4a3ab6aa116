// exercises: #version 150 compatibility fragment stage: gl_Color (the interpolated gl_FrontColor), gl_TexCoord[0], texture() in a compatibility profile, gl_FragColor output
#version 150 compatibility

uniform sampler2D tex;

void main()
{
    vec4 t = texture(tex, gl_TexCoord[0].st);
    gl_FragColor = vec4(gl_Color.rgb * (0.4 + 0.6 * t.rgb), 1.0);
}
