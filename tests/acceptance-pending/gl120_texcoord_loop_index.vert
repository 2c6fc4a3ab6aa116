// exercises: GLSL 1.20 gl_TexCoord[i] and gl_TextureMatrix[i] indexed by a loop counter, gl_TexCoord redeclared with an explicit size (a constant-bound loop over the coordinate sets, as multitexturing examples write it)
// pending: E0217 `gl_TexCoord` indexed by a value that is not a constant (a loop counter over a redeclared gl_TexCoord[2])
#version 120

const int SETS = 2;
varying vec4 gl_TexCoord[SETS];   // redeclared with a size, as indexing by a variable requires

void main()
{
    for (int i = 0; i < SETS; i++)
        gl_TexCoord[i] = gl_TextureMatrix[i] * gl_MultiTexCoord0 * (1.0 + float(i));
    gl_Position = ftransform();
}
