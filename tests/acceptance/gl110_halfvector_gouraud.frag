// exercises: GLSL 1.10 primary plus secondary colour (gl_Color + gl_SecondaryColor) with a clamp, as GL_SEPARATE_SPECULAR_COLOR adds them after texturing
#version 110

void main()
{
    gl_FragColor = vec4(clamp(gl_Color.rgb + gl_SecondaryColor.rgb * 0.5, 0.0, 1.0), 1.0);
}
