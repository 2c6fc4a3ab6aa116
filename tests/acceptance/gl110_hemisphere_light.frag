// exercises: GLSL 1.10 hemisphere-lit colour gl_Color times an ambient-occlusion texture on gl_TexCoord[0]
#version 110

uniform sampler2D occlusion;

void main()
{
    float ao = texture2D(occlusion, gl_TexCoord[0].st).g;
    gl_FragColor = vec4(gl_Color.rgb * (0.4 + 0.6 * ao), 1.0);
}
