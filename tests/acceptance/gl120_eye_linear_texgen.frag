// exercises: GLSL 1.20 texture2DProj on gl_TexCoord[1] (the generated projective coordinate) over a base texture on gl_TexCoord[0]
#version 120

uniform sampler2D baseTex;
uniform sampler2D projTex;

void main()
{
    vec3 base = texture2D(baseTex, gl_TexCoord[0].st).rgb;
    vec3 proj = texture2DProj(projTex, gl_TexCoord[1]).rgb;
    gl_FragColor = vec4(base * 0.6 + proj * 0.4, 1.0);
}
