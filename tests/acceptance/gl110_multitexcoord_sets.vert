// exercises: GLSL 1.10 several texture coordinate sets: gl_MultiTexCoord0 to gl_MultiTexCoord7 attributes, gl_TexCoord[0..3] outputs, gl_TextureMatrix[1..3], gl_MaxTextureCoords, gl_ModelViewProjectionMatrix; nine vertex inputs in all (gl_Vertex and eight coordinate sets), within GL's 16 attributes
#version 110

void main()
{
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_TextureMatrix[1] * (gl_MultiTexCoord1 * vec4(2.0, 2.0, 1.0, 1.0));
    gl_TexCoord[2] = gl_TextureMatrix[2] * (gl_MultiTexCoord2 + gl_MultiTexCoord3) * 0.5;
    vec4 sum = gl_MultiTexCoord4 + gl_MultiTexCoord5 + gl_MultiTexCoord6 + gl_MultiTexCoord7;
    gl_TexCoord[3] = gl_TextureMatrix[3] * vec4(sum.xy * 0.25, float(gl_MaxTextureCoords) / 8.0, 1.0);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
