// exercises: GLSL 1.10 gl_TexCoord[0..2] read as colours (eye position, object position, eye normal), mixed with weights
#version 110

void main()
{
    vec3 c = 0.4 * clamp(gl_TexCoord[0].xyz + vec3(0.0, 0.0, 0.5), 0.0, 1.0) + 0.4 * gl_TexCoord[1].xyz + 0.2 * gl_TexCoord[2].xyz;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
