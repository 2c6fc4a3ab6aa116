// exercises: GLSL 1.10 reading piecewise-written gl_TexCoord[0] (all four components) and gl_TexCoord[1], gl_Color
#version 110

uniform sampler2D tex;

void main()
{
    vec3 a = texture2D(tex, gl_TexCoord[0].st * gl_TexCoord[0].q).rgb;
    vec3 b = texture2D(tex, gl_TexCoord[1].xy * 0.5).rgb;
    gl_FragColor = vec4((a * 0.6 + b * 0.4) * gl_Color.rgb * (0.5 + gl_TexCoord[0].p), 1.0);
}
