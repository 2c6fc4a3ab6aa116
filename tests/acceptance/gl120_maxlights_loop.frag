// exercises: GLSL 1.20 fixed-function colour sum: gl_Color plus gl_SecondaryColor (GL_SEPARATE_SPECULAR_COLOR), alpha from the primary colour
#version 120

void main()
{
    gl_FragColor = vec4(min(gl_Color.rgb + gl_SecondaryColor.rgb, 1.0), gl_Color.a);
}
