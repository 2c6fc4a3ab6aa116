// exercises: GLSL 1.10 fragment side of vertex fog: gl_Color (fogged per vertex), gl_FogFragCoord for an extra distance darkening, gl_Fog.density, a texture on gl_TexCoord[0]
#version 110

uniform sampler2D tex;

void main()
{
    vec4 t = texture2D(tex, gl_TexCoord[0].st);
    float haze = exp(-gl_Fog.density * max(gl_FogFragCoord - 2.0, 0.0));
    gl_FragColor = vec4(t.rgb * gl_Color.rgb * (0.5 + 0.5 * haze), gl_Color.a);
}
