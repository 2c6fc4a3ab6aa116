// exercises: GLSL 1.20 gl_TexCoord[i] redeclared with a size (varying vec4 gl_TexCoord[2]) and read in a constant-bound loop, two texture units
// pending: E0217 `gl_TexCoord` indexed by a value that is not a constant (a loop counter over a redeclared gl_TexCoord[2])
#version 120

uniform sampler2D tex0;
varying vec4 gl_TexCoord[2];

void main()
{
    vec3 c = vec3(0.0);
    for (int i = 0; i < 2; i++)
        c += texture2D(tex0, gl_TexCoord[i].st).rgb * 0.5;
    gl_FragColor = vec4(c, 1.0);
}
