// exercises: GLSL 1.10 compatibility built-ins: gl_Vertex, gl_Normal, gl_Color, gl_MultiTexCoord0, gl_ModelViewProjectionMatrix, gl_NormalMatrix, writing gl_FrontColor, gl_FrontSecondaryColor, gl_TexCoord[0] and gl_TexCoord[1], paired with its fragment shader
#version 110

void main()
{
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    gl_FrontColor = vec4(gl_Color.rgb * (0.5 + 0.5 * n.z), 1.0);
    gl_FrontSecondaryColor = vec4(n * 0.5 + 0.5, 1.0);
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_TexCoord[1] = vec4(gl_MultiTexCoord0.yx, 0.0, 1.0);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
