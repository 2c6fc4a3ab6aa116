// exercises: #version 150 compatibility fragment stage reading gl_Color (front or back colour as the two-side state selects), gl_TexCoord[0], gl_FrontFacing, gl_FragColor
#version 150 compatibility

uniform sampler2D tex;

void main()
{
    vec3 t = texture(tex, gl_TexCoord[0].st).rgb;
    float side = gl_FrontFacing ? 1.0 : 0.8;
    gl_FragColor = vec4(gl_Color.rgb * (0.5 + 0.5 * t) * side, 1.0);
}
